#include "hipan/viz/replay.h"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <set>

#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/robot/robot_shape.h"
#include "hipan/robot/robot_spec.h"
#include "hipan/viz/nav_figures.h"
#include "hipan/viz/world_render.h"
#include "hipan/world/world_io.h"

namespace hipan {

namespace fs = std::filesystem;

namespace {

std::string hex(const Rgb& c) {
  const auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  return fmt::format("#{:02x}{:02x}{:02x}", byte(c.r), byte(c.g), byte(c.b));
}

// what the page copies from the npm package: the module build and the orbit controls
struct VendorFile {
  const char* from;  // under node_modules/three
  const char* to;    // under vendor/
};
constexpr VendorFile kVendor[] = {{"build/three.module.js", "three.module.js"},
                                  {"build/three.core.js", "three.core.js"},
                                  {"examples/jsm/controls/OrbitControls.js", "OrbitControls.js"},
                                  {"LICENSE", "three-LICENSE"}};

// the go1's leg chain (../shared/reference/unitree-go1.md, as in assets/go1/go1.xml), in metres
constexpr struct {
  double hip_x{0.1881}, hip_y{0.04675}, thigh_y{0.08}, thigh{0.213}, calf{0.213}, foot_radius{0.023};
} kLeg;

// a sample's value to the millimetre (milliradian): the file stays small and reads as written
double r3(double v) { return std::round(v * 1000.0) / 1000.0; }

}  // namespace

nlohmann::json replay_json(const ReplayScene& s) {
  require(s.world != nullptr, "replay", "a scene needs its world");
  nlohmann::json j;
  j["format"] = "hipan-replay/1";
  j["family"] = s.family;
  j["world_seed"] = s.world_seed;
  j["run_seed"] = s.run_seed;
  j["task"] = {{"id", s.task_id},
               {"start", {s.start.x(), s.start.y(), s.start.z()}},
               {"goal", {s.goal.x(), s.goal.y(), s.world->ground_height(s.goal.x(), s.goal.y())}},
               {"shortest_path_m", s.shortest_path_m}};
  nlohmann::json path = nlohmann::json::array();
  for (const Vec2& p : s.path) path.push_back({p.x(), p.y(), s.world->ground_height(p.x(), p.y())});
  j["path"] = path;
  nlohmann::json kinds;
  for (BoxKind k : {BoxKind::kWall, BoxKind::kTable, BoxKind::kFloating, BoxKind::kBlock, BoxKind::kTile}) {
    kinds[box_kind_name(k)] = hex(kind_color(k));
  }
  j["colors"] = {{"kinds", kinds}, {"start", hex(kStartColor)}, {"goal", hex(kGoalColor)}, {"path", hex(kPathColor)}};
  // the camera's mount in the body frame and its optics (the first-person view)
  j["camera"] = {{"position", {s.camera.position.x(), s.camera.position.y(), s.camera.position.z()}},
                 {"pitch", s.camera.pitch},
                 {"vfov_deg", s.camera.vfov_deg},
                 {"aspect", static_cast<double>(s.camera.width) / s.camera.height},
                 {"clip", s.camera.clip}};
  const RobotSpec& spec = RobotSpec::go1();
  const RobotShapeConfig body;
  j["robot"] = {{"joint_names", spec.joint_names},
                {"nominal_height", spec.nominal_height},
                // the body tier's box (RobotShapeConfig): the trunk section over the hips
                {"half_extents", {body.half_length, body.half_width, body.half_thickness}},
                // the legs' kinematic chain (../shared/reference/unitree-go1.md): the hip joint's
                // offset from the trunk (+front/-rear, +left/-right), the thigh's from the hip (y),
                // the thigh and the calf
                {"legs",
                 {{"hip", {kLeg.hip_x, kLeg.hip_y}},
                  {"thigh_y", kLeg.thigh_y},
                  {"thigh_length", kLeg.thigh},
                  {"calf_length", kLeg.calf},
                  {"foot_radius", kLeg.foot_radius}}}};
  // each run's name and colour as the figures give them: by method, or by method and tier when
  // one method ran on both tiers
  std::vector<std::string> labels;
  for (const auto& r : s.runs) labels.push_back(r.method);
  if (std::set<std::string>(labels.begin(), labels.end()).size() < labels.size()) {
    for (size_t i = 0; i < labels.size(); ++i) labels[i] = fmt::format("{} ({})", s.runs[i].method, s.runs[i].tier);
  }
  nlohmann::json runs = nlohmann::json::array();
  for (size_t i = 0; i < s.runs.size(); ++i) {
    const ReplayScene::Run& r = s.runs[i];
    nlohmann::json run{{"method", r.method},   {"label", labels[i]},  {"tier", r.tier},
                       {"outcome", r.outcome}, {"success", r.success}, {"time_s", r.time_s},
                       {"spl", r.spl},         {"collisions", r.collisions},
                       {"color", hex(method_color(labels, labels[i]))}};
    // columns, not rows: t, x, y, z (the trunk's height above the world's z = 0), yaw, roll,
    // pitch, collision, and the joints when recorded
    nlohmann::json t, x, y, z, yaw, roll, pitch, hit, q;
    bool joints = !r.samples.empty();
    for (const auto& p : r.samples) {
      t.push_back(r3(p.t)), x.push_back(r3(p.x)), y.push_back(r3(p.y)), yaw.push_back(r3(p.yaw));
      roll.push_back(r3(p.roll)), z.push_back(r3(s.world->ground_height(p.x, p.y) + p.height));
      pitch.push_back(r3(p.pitch)), hit.push_back(static_cast<int>(p.collision));
      joints = joints && p.has_joints;
    }
    run["samples"] = {{"t", t}, {"x", x}, {"y", y}, {"z", z}, {"yaw", yaw}, {"roll", roll}, {"pitch", pitch},
                      {"collision", hit}};
    if (joints) {
      for (const auto& p : r.samples) {
        nlohmann::json row = nlohmann::json::array();
        for (float v : p.joints) row.push_back(r3(v));
        q.push_back(row);
      }
      run["samples"]["joints"] = q;
    }
    runs.push_back(run);
  }
  j["runs"] = runs;
  return j;
}

fs::path viewer_assets_dir() {
  const fs::path dir = fs::path(HIPAN_SOURCE_DIR) / "src" / "hipan" / "viz" / "web";
  for (const char* f : {"index.html", "viewer.js"}) {
    if (!fs::exists(dir / f)) throw Error(fmt::format("hipan view: the viewer's {} is missing from {}", f, dir.string()));
  }
  for (const VendorFile& v : kVendor) {
    if (!fs::exists(dir / "node_modules" / "three" / v.from)) {
      throw Error(fmt::format("hipan view: three.js is not installed ({} is missing): run scripts/setup, which runs "
                              "`npm ci` in {}",
                              (dir / "node_modules" / "three" / v.from).string(), dir.string()));
    }
  }
  return dir;
}

void write_replay(const ReplayScene& scene, const fs::path& out) {
  const nlohmann::json replay = replay_json(scene);  // checks the scene before anything is written
  const fs::path assets = viewer_assets_dir();
  if (fs::exists(out) && !fs::exists(out / "replay.json")) {
    throw UsageError(fmt::format("{}: exists and is not a viewer folder (no replay.json); not replaced", out.string()));
  }
  require_writable_output(out);
  // built beside the target, then renamed: a failure leaves no half-written folder
  FolderTransaction folder(out);
  const fs::path tmp = folder.path();
  fs::create_directories(tmp / "vendor");
  for (const char* f : {"index.html", "viewer.js"}) fs::copy_file(assets / f, tmp / f);
  for (const VendorFile& v : kVendor) fs::copy_file(assets / "node_modules" / "three" / v.from, tmp / "vendor" / v.to);
  save_world(*scene.world, tmp / "world.json");
  write_json_atomic(tmp / "replay.json", replay, -1);
  folder.commit();
}

}  // namespace hipan
