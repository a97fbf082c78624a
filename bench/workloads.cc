#include "workloads.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <nlohmann/json.hpp>

#include "embree_scene.h"
#include "hipan/core/error.h"
#include "hipan/core/parallel.h"
#include "hipan/core/rng.h"
#include "hipan/sense/depth_renderer.h"
#include "hipan/sense/local_maps.h"
#include "hipan/sim/sim_batch.h"
#include "hipan/tasks/locomotion.h"
#include "hipan/tasks/locomotion_eval.h"
#include "hipan/plan/task_sampler.h"
#include "hipan/world/maps.h"

namespace hipan::bench {

using nlohmann::json;

double median_seconds(const std::function<void()>& fn, int repeats) {
  fn();
  std::vector<double> t;
  for (int i = 0; i < std::max(1, repeats); ++i) {
    const auto start = std::chrono::steady_clock::now();
    fn();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

std::pair<Vec2, Vec2> far_corners(const Planner& planner) {
  const auto& comp = planner.components();
  const auto& st = planner.traversability().standing;
  std::map<int, int> sizes;
  for (size_t c = 0; c < comp.size(); ++c) if (comp[c] >= 0 && st[c]) sizes[comp[c]]++;
  int best = -1, best_size = 0;
  for (const auto& [id, n] : sizes) {
    if (n > best_size) best = id, best_size = n;
  }
  int lo = -1, hi = -1;
  double lo_v = 1e18, hi_v = -1e18;
  for (size_t c = 0; c < comp.size(); ++c) {
    if (comp[c] != best || !st[c]) continue;
    const Vec2 p = planner.cell_center(static_cast<int>(c));
    if (p.x() + p.y() < lo_v) lo_v = p.x() + p.y(), lo = static_cast<int>(c);
    if (p.x() + p.y() > hi_v) hi_v = p.x() + p.y(), hi = static_cast<int>(c);
  }
  return {planner.cell_center(lo), planner.cell_center(hi)};
}

json bench_world(int repeats) {
  const FamilyConfig family = load_family("complex-2");
  const uint64_t seed = family.benchmark_seed;
  World world;
  const double t_world = median_seconds([&] { world = generate_world(family, seed); }, repeats);
  const double t_maps = median_seconds([&] { WorldMaps::build(world); }, repeats);
  const WorldMaps maps = WorldMaps::build(world);
  const RobotShape shape;
  const double t_trav = median_seconds([&] { Traversability::build(maps, shape); }, repeats);
  const Traversability trav = Traversability::build(maps, shape);
  const double t_gvd = median_seconds([&] { Gvd::build(trav); }, repeats);
  const Planner planner(world);
  const auto [from, to] = far_corners(planner);
  PlannedPath path;
  const double t_path = median_seconds([&] { path = planner.shortest_path(from, to); }, repeats);
  PlannedPath gpath;
  const double t_gpath = median_seconds([&] { gpath = planner.gvd_path(from, to); }, repeats);
  TaskSamplerConfig tasks_config;  // 3 bands x 100 tasks
  // what `hipan world tasks` does: build the planner, then sample and measure l
  const double t_tasks = median_seconds(
      [&] {
        const Planner fresh(world);
        sample_tasks(fresh, tasks_config, 0);
      },
      std::max(1, repeats / 3));
  const double world_maps_ms = 1e3 * (t_world + t_maps);
  // targets from the foundation issue; a ratio <= 1 meets the target
  return {{"benchmark", "world"},
          {"family", "complex-2"},
          {"world_seed", seed},
          {"repeats", repeats},
          {"world_ms", 1e3 * t_world},
          {"maps_ms", 1e3 * t_maps},
          {"world_with_maps_ms", world_maps_ms},
          {"world_with_maps_target_ms", 50.0},
          {"world_with_maps_ratio_vs_target", world_maps_ms / 50.0},
          {"traversability_ms", 1e3 * t_trav},
          {"gvd_ms", 1e3 * t_gvd},
          {"gvd_target_ms", 30.0},
          {"gvd_ratio_vs_target", 1e3 * t_gvd / 30.0},
          {"shortest_path_ms", 1e3 * t_path},
          {"shortest_path_m", path.length},
          {"shortest_path_target_ms", 10.0},
          {"shortest_path_ratio_vs_target", 1e3 * t_path / 10.0},
          {"gvd_path_ms", 1e3 * t_gpath},
          {"tasks_300_s", t_tasks},
          {"tasks_300_target_s", 2.0},
          {"tasks_300_ratio_vs_target", t_tasks / 2.0}};
}

std::vector<BasePose> standing_poses(const Planner& planner, int n, uint64_t seed) {
  const std::vector<int> cells = planner.standing_cells();
  Rng rng(seed);
  std::vector<BasePose> poses;
  for (int i = 0; i < n; ++i) {
    const Vec2 p = planner.cell_center(cells[rng.uniform_int(cells.size())]);
    BasePose b;
    b.position = {p.x(), p.y(), planner.world().ground_height(p.x(), p.y()) + rng.uniform(0.15, 0.40)};
    b.roll = rng.uniform(-0.3, 0.3);
    b.pitch = rng.uniform(-0.2, 0.2);
    b.yaw = rng.uniform(-kPi, kPi);
    poses.push_back(b);
  }
  return poses;
}

json bench_depth(int repeats) {
  const FamilyConfig family = load_family("complex-2");
  const World world = generate_world(family, family.benchmark_seed);
  const Planner planner(world);
  const CameraConfig camera;
  const DepthRenderer renderer(world, camera);
  const auto bases = standing_poses(planner, 32, 7);
  std::vector<CameraPose> poses;
  for (const auto& b : bases) poses.push_back(camera_pose(camera, b));
  std::vector<float> image(renderer.pixels());
  // one core each: a frame is rendered on the calling thread
  const double ours = median_seconds([&] { for (const auto& p : poses) renderer.render(p, image.data()); },
                                     repeats) / poses.size();
  double ref = 0;
  {
    // embree's device limits the whole process's tbb pool to its thread count while
    // it lives, so it is gone before the batch runs
    const EmbreeScene embree(renderer.mesh());
    ref = median_seconds([&] { for (const auto& p : poses) embree.render(camera, p, image.data()); },
                         std::max(1, repeats / 3)) / poses.size();
  }
  // a batch of robots over the pool, against the same batch on one thread
  std::vector<float> batch;
  const double batch_all = median_seconds([&] { renderer.render_batch(poses, batch); }, repeats) / poses.size();
  double batch_one = 0;
  {
    const ThreadLimit one(1);
    batch_one = median_seconds([&] { renderer.render_batch(poses, batch); }, repeats) / poses.size();
  }
  // a pair of local-map crops for one robot
  const WorldMaps& maps = planner.maps();
  const LocalMapsConfig mc;
  std::vector<float> m3(mc.map3d_size()), m25(mc.map25d_size());
  const double crops = median_seconds([&] {
    for (int k = 0; k < 100; ++k) {
      for (const auto& b : bases) crop_local_maps(maps, mc, {b.position.x(), b.position.y(), b.yaw}, m3.data(), m25.data());
    }
  }, repeats) / (100.0 * bases.size());
  return {{"benchmark", "depth"},
          {"family", "complex-2"},
          {"world_seed", family.benchmark_seed},
          {"boxes", world.boxes.size()},
          {"triangles", renderer.mesh().triangle_count()},
          {"image", {camera.width, camera.height}},
          {"frames", poses.size()},
          {"ms_per_frame", 1e3 * ours},
          {"embree_ms_per_frame", 1e3 * ref},
          {"speedup_vs_embree", ref / ours},
          {"target_ms_per_frame", 2.5},
          {"batch_ms_per_frame", 1e3 * batch_all},
          {"batch_thread_scaling", batch_one / batch_all},
          {"crop_pair_us", 1e6 * crops},
          {"crop_pair_target_us", 20.0}};
}

namespace {

// bare mujoco: the same robots standing under the same pd, with nothing else per step
double raw_physics_steps_per_s(const SimModel& model, const std::vector<Vec3>& spawns, int steps) {
  const mjModel* base = model.model();
  const RobotIndex& ix = model.index();
  const RobotSpec& spec = RobotSpec::go1();
  std::vector<mjData*> data;
  for (const Vec3& p : spawns) {
    mjData* d = mj_makeData(base);
    for (int k = 0; k < 3; ++k) d->qpos[ix.root_qpos + k] = p[k];
    for (int j = 0; j < kNumJoints; ++j) d->qpos[ix.qpos[j]] = spec.q0[j];
    mj_forward(base, d);
    data.push_back(d);
  }
  const auto start = std::chrono::steady_clock::now();
  for (mjData* d : data) {
    for (int s = 0; s < steps; ++s) {
      for (int j = 0; j < kNumJoints; ++j) {
        d->ctrl[ix.actuator[j]] = std::clamp(spec.kp * (spec.q0[j] - d->qpos[ix.qpos[j]]) - spec.kd * d->qvel[ix.dof[j]],
                                             -spec.torque_limit[j], spec.torque_limit[j]);
      }
      mj_step(base, d);
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (mjData* d : data) mj_deleteData(d);
  return static_cast<double>(steps) * spawns.size() / wall;
}

// our batch: policy steps of zero actions (standing), physics steps per second
double env_physics_steps_per_s(const SimModel& model, const std::vector<Vec3>& spawns, int policy_steps) {
  SimConfig config;
  SimBatch sim(model, static_cast<int>(spawns.size()), 1, config);
  std::vector<int> ids;
  for (size_t i = 0; i < spawns.size(); ++i) {
    sim.set_spawn(static_cast<int>(i), spawns[i], 0.0);
    ids.push_back(static_cast<int>(i));
  }
  sim.reset(ids);
  const std::vector<float> zeros(spawns.size() * kNumJoints, 0.0f);
  const auto start = std::chrono::steady_clock::now();
  for (int s = 0; s < policy_steps; ++s) sim.step(zeros);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return static_cast<double>(policy_steps) * config.decimation * spawns.size() / wall;
}

}  // namespace

double median_of(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

namespace {
mjtNum clock_us() {
  return static_cast<mjtNum>(
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now().time_since_epoch()).count());
}
}  // namespace

MujocoTimers::MujocoTimers() { mjcb_time = clock_us; }
MujocoTimers::~MujocoTimers() { mjcb_time = nullptr; }

LocomotionRollout::LocomotionRollout(const std::filesystem::path& sim_config, int robots, uint64_t seed,
                                     double terrain_resolution)
    : policy(PolicyFile::load(config_dir().parent_path() / "models" / "lowlevel" / "teacher.safetensors")) {
  LocomotionConfig c = LocomotionConfig::from_config(
      ConfigReader::load(config_dir() / "train" / "locomotion-teacher.yaml").child("env"));
  c.sim_config = sim_config;
  if (terrain_resolution > 0) c.terrain.resolution = terrain_resolution;
  c.gait = GaitPrior::from_json(policy.metadata("gait", "{}"), "policy");
  env = std::make_unique<LocomotionEnv>(c, robots, seed);
  policy.require_layout(env->obs_layout());
  obs.resize(static_cast<size_t>(robots) * env->obs_layout().size());
  actions.resize(static_cast<size_t>(robots) * kNumJoints);
}

void LocomotionRollout::step() { policy_step(*env, policy, obs, actions, result); }

double locomotion_samples_per_s(const std::filesystem::path& sim_config, int robots, int steps,
                                 double terrain_resolution) {
  LocomotionRollout r(sim_config, robots, 7, terrain_resolution);
  for (int s = 0; s < steps / 4; ++s) r.step();  // the robots off their spawns, some walking
  const auto start = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; ++s) r.step();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return static_cast<double>(steps) * robots / wall;
}

json bench_physics(int repeats) {
  const FamilyConfig family = load_family("complex-2");
  const World world = generate_world(family, family.benchmark_seed);
  const Planner planner(world);
  const auto model = SimModel::build(&world);
  const auto flat = SimModel::build(nullptr);
  std::vector<Vec3> spawns, flat_spawns;
  for (const BasePose& b : standing_poses(planner, 8, 3)) {
    spawns.push_back({b.position.x(), b.position.y(), world.ground_height(b.position.x(), b.position.y()) + 0.32});
    flat_spawns.push_back({b.position.x(), b.position.y(), 0.32});
  }
  const int policy_steps = 100;  // 2 s
  std::vector<double> raw, env, env1, env_flat;
  for (int r = 0; r < std::max(1, repeats / 3); ++r) {
    raw.push_back(raw_physics_steps_per_s(*model, spawns, policy_steps * 4));
    {
      const ThreadLimit one(1);
      env1.push_back(env_physics_steps_per_s(*model, spawns, policy_steps));
      env_flat.push_back(env_physics_steps_per_s(*flat, flat_spawns, policy_steps));
    }
    env.push_back(env_physics_steps_per_s(*model, spawns, policy_steps));
  }
  // the locomotion task's own roll-out (issue #18): today's training physics and terrain against
  // the reference settings and v1-v7's terrain, alternated in one run so that both see the same
  // machine
  std::vector<double> loco, loco_ref;
  const int loco_robots = 256, loco_steps = 48;
  for (int r = 0; r < std::max(1, repeats / 3); ++r) {
    loco.push_back(
        locomotion_samples_per_s(config_dir() / "sim" / "training.yaml", loco_robots, loco_steps));
    loco_ref.push_back(locomotion_samples_per_s(config_dir() / "sim" / "reference.yaml", loco_robots, loco_steps,
                                                kReferenceTerrainResolution));
  }
  const double raw_m = median_of(raw), env1_m = median_of(env1), env_m = median_of(env);
  return {{"benchmark", "physics"},
          {"family", "complex-2"},
          {"world_seed", family.benchmark_seed},
          {"robots", spawns.size()},
          {"raw_physics_steps_per_s", raw_m},
          {"env_physics_steps_per_s", env1_m},
          {"ratio_vs_raw", env1_m / raw_m},
          {"ratio_target", 0.9},
          {"env_physics_steps_per_s_all_threads", env_m},
          {"thread_scaling", env_m / env1_m},
          {"thread_scaling_target", 1.8},
          {"flat_env_physics_steps_per_s", median_of(env_flat)},
          {"flat_target_steps_per_s", 35000.0},
          {"locomotion_robots", loco_robots},
          {"locomotion_samples_per_s", median_of(loco)},
          {"locomotion_samples_per_s_reference", median_of(loco_ref)},
          {"locomotion_speedup", median_of(loco) / median_of(loco_ref)},
          {"locomotion_speedup_target", 3.0}};
}

std::vector<std::string> bench_names() { return {"world", "depth", "physics", "rl", "body", "navigation", "tier", "onboard", "distributed"}; }

json run_bench(const std::string& name, int repeats, const std::string& tier) {
  if (!tier.empty() && name != "navigation") throw UsageError("--tier: only the navigation benchmark has a tier");
  if (name == "world") return bench_world(repeats);
  if (name == "depth") return bench_depth(repeats);
  if (name == "physics") return bench_physics(repeats);
  if (name == "rl") return bench_rl(repeats);
  if (name == "body") return bench_body(repeats);
  if (name == "navigation") return bench_navigation(repeats, tier.empty() ? "body" : tier);
  if (name == "tier") return bench_tier(repeats);
  if (name == "onboard") return bench_onboard(repeats);
  if (name == "distributed") return bench_distributed(repeats);
  std::string known;
  for (const auto& n : bench_names()) known += (known.empty() ? "" : ", ") + n;
  throw UsageError("unknown benchmark '" + name + "' (known: " + known + ")");
}

}  // namespace hipan::bench
