#include "hipan/eval/evaluation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hipan/core/config.h"
#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/core/rng.h"
#include "hipan/plan/task_sampler.h"
#include "hipan/sense/sense_config.h"
#include "hipan/world/family.h"

namespace hipan {

namespace fs = std::filesystem;

EvalConfig EvalConfig::from_config(const ConfigReader& c) {
  EvalConfig e;
  e.time_base = c.get_positive("time_base", e.time_base);
  e.time_per_m = c.get_nonnegative("time_per_m", e.time_per_m);
  e.success_radius = c.get_positive("success_radius", e.success_radius);
  e.body = BodyConfig::from_config(c.child("body"));
  e.trajectory_hz = c.get_positive("trajectory_hz", e.trajectory_hz);
  e.record_joints = c.get_bool("record_joints", e.record_joints);
  e.physics = PhysicsTierConfig::defaults();
  // the tier's keys (low_level, motion, sim_file, dr_file, dr, pushes, settle_s, low_level_steps);
  // the command line's --low-level, --dr and --pushes go over them
  e.physics.read(c.child("physics"));
  return e;
}

EvalFiles EvalFiles::defaults() {
  EvalFiles f;
  f.eval = config_dir() / "nav" / "eval.yaml";
  f.sense = config_dir() / "sense.yaml";
  f.navigators = config_dir() / "nav" / "navigators.yaml";
  return f;
}

EvalConfig EvalConfig::load_default() { return load(EvalFiles::defaults()); }

EvalConfig EvalConfig::load(const EvalFiles& files) {
  const ConfigReader c = ConfigReader::load(files.eval);
  EvalConfig e = from_config(c);
  const SenseConfig sense = SenseConfig::load(files.sense);
  e.camera = sense.camera;
  e.maps = sense.maps;
  if (files.response.empty()) {
    e.response = default_response();
  } else {
    if (!ConfigReader::exists(files.response)) {
      throw UsageError(fmt::format("--response: {} does not exist (a hipan-response/1 file from `hipan eval "
                                   "locomotion --calibrate`)",
                                   files.response.string()));
    }
    e.response = ResponseModel::load(files.response);
  }
  e.navigators_file = files.navigators;
  // the scan camera: the d435i's optics at a lower resolution (the range scan needs no more)
  const ConfigReader cam = c.child("camera");
  e.camera.width = static_cast<int>(cam.get_int("width", e.camera.width));
  e.camera.height = static_cast<int>(cam.get_int("height", e.camera.height));
  if (e.camera.width < 8 || e.camera.height < 8) cam.fail("width", "a camera of at least 8 x 8 pixels");
  c.check_unknown();
  return e;
}

std::unique_ptr<NavWorld> NavWorld::build(const std::string& family, uint64_t world_seed, int per_band,
                                          const PlannerConfig& planner) {
  const FamilyConfig f = load_family(family);
  auto w = std::make_unique<NavWorld>();
  w->family = family;
  w->world_seed = world_seed;
  // always the full benchmark set (SPEC §2: 100 per band), then its first per_band of each band,
  // so a smaller run is a subset with the same task ids; a seed whose first obstacle placement
  // cannot fill the bands is drawn again (generate_task_world's rule, issue #44)
  generate_task_world(f, world_seed, planner, TaskSamplerConfig::benchmark(), world_seed, w->world, w->planner,
                      w->tasks);
  w->body = std::make_unique<BodyWorld>(w->planner->maps(), w->planner->shape());
  std::map<std::pair<double, double>, int> kept;
  std::vector<NavTask> subset;
  for (const NavTask& t : w->tasks.tasks) {
    if (kept[{t.band[0], t.band[1]}]++ < per_band) subset.push_back(t);
  }
  w->tasks.tasks = std::move(subset);
  return w;
}

std::unique_ptr<NavWorld> NavWorld::from(World world, TaskSet tasks, const PlannerConfig& planner) {
  if (tasks.world_family != world.family || tasks.world_seed != world.seed) {
    throw UsageError(fmt::format("the tasks belong to world '{}' seed {}, not to this world ('{}' seed {})",
                                 tasks.world_family, tasks.world_seed, world.family, world.seed));
  }
  auto w = std::make_unique<NavWorld>();
  w->family = world.family;
  w->world_seed = world.seed;
  w->world = std::move(world);
  w->planner = std::make_unique<Planner>(w->world, planner);
  w->body = std::make_unique<BodyWorld>(w->planner->maps(), w->planner->shape());
  w->tasks = std::move(tasks);
  return w;
}

void NavWorld::ensure_renderer(const CameraConfig& camera) {
  if (!renderer) renderer = std::make_unique<DepthRenderer>(world, camera);
}

void NavWorld::ensure_physics(const PhysicsTierConfig& config) {
  if (!physics) physics = std::make_unique<PhysicsWorld>(world, config);
}

std::unique_ptr<NavTier> make_tier(const NavWorld& w, const EvalConfig& config) {
  check_tier_name(config.tier, "--tier");
  if (config.tier == "body") return std::make_unique<BodyTier>(*w.body, config.response, config.body);
  if (config.tier == "physics") {
    require(w.physics != nullptr, "make_tier", "the physics tier needs NavWorld::ensure_physics first");
    return std::make_unique<PhysicsTier>(*w.physics);
  }
  throw Error(fmt::format("make_tier: tier '{}' is named but not built here", config.tier));
}

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::kReached: return "reached";
    case Outcome::kFall: return "fall";
    case Outcome::kTimeout: break;
  }
  return "timeout";
}

double episode_spl(bool success, double shortest, double travelled) {
  if (!success || shortest <= 0) return 0.0;
  return shortest / std::max(travelled, shortest);
}

int count_collisions(const std::vector<uint8_t>& flags) {
  int n = 0;
  bool prev = false;
  for (uint8_t f : flags) {
    if (f && !prev) ++n;
    prev = f != 0;
  }
  return n;
}

std::vector<FamilySummary> summarize(const std::vector<EpisodeRecord>& episodes) {
  // (method, tier, family) -> (run seed, world seed) -> episodes
  std::map<std::array<std::string, 3>, std::map<std::pair<uint64_t, uint64_t>, std::vector<const EpisodeRecord*>>>
      groups;
  for (const auto& e : episodes) groups[{e.method, e.tier, e.family}][{e.run_seed, e.world_seed}].push_back(&e);
  std::vector<FamilySummary> out;
  for (const auto& [key, runs] : groups) {
    FamilySummary s;
    s.method = key[0], s.tier = key[1], s.family = key[2];
    std::vector<double> sr, spl;
    double coll = 0, falls = 0;
    for (const auto& [seed, eps] : runs) {
      double ok = 0, sp = 0;
      for (const EpisodeRecord* e : eps) ok += e->success, sp += e->spl, coll += e->collisions, falls += e->fell;
      sr.push_back(100.0 * ok / eps.size());
      spl.push_back(100.0 * sp / eps.size());
      s.episodes += static_cast<int>(eps.size());
    }
    s.seeds = static_cast<int>(runs.size());
    auto mean_std = [](const std::vector<double>& v, double* m, double* sd) {
      double a = 0;
      for (double x : v) a += x;
      *m = a / v.size();
      double q = 0;
      for (double x : v) q += (x - *m) * (x - *m);
      *sd = v.size() > 1 ? std::sqrt(q / (v.size() - 1)) : 0.0;
    };
    mean_std(sr, &s.sr_mean, &s.sr_std);
    mean_std(spl, &s.spl_mean, &s.spl_std);
    s.collisions_mean = coll / std::max(1, s.episodes);
    s.fall_rate = 100.0 * falls / std::max(1, s.episodes);
    out.push_back(s);
  }
  return out;
}

EpisodeObserver::EpisodeObserver(const NavWorld& world, const NavNeeds& needs, const EvalConfig& config)
    : world_(world), needs_(needs), config_(config) {
  require(!needs.depth || world.renderer != nullptr, "EpisodeObserver", "the navigator needs depth: call ensure_renderer");
  if (needs.depth) depth_.resize(static_cast<size_t>(world.renderer->pixels()));
  if (needs.local_maps) map3d_.resize(config.maps.map3d_size()), map25d_.resize(config.maps.map25d_size());
}

const NavObservation& EpisodeObserver::observe(const NavTier& tier, const NavTask& task, double time,
                                               const Command& last) {
  const TierState& s = tier.state();
  NavObservation& obs = obs_;
  obs.time = time;
  if (needs_.depth) {
    // the camera rides on the trunk: its pose from the tier's position, roll, pitch and yaw
    const CameraConfig& camera = world_.renderer->camera();
    BasePose base;
    base.position = {s.x, s.y, s.z};
    base.roll = s.roll, base.pitch = s.pitch, base.yaw = s.yaw;
    world_.renderer->render(camera_pose(camera, base), depth_.data());
    obs.depth = depth_.data();
    obs.camera = &camera;
  }
  if (needs_.local_maps) {
    crop_local_maps(world_.planner->maps(), config_.maps, PlanarPose{s.x, s.y, s.yaw}, map3d_.data(), map25d_.data());
    obs.map3d = map3d_.data(), obs.map25d = map25d_.data();
  }
  if (needs_.privileged) obs.true_state = &s;
  obs.proprioception = {static_cast<float>(s.vx), static_cast<float>(s.vy), static_cast<float>(s.wz),
                        static_cast<float>(s.height), static_cast<float>(s.roll), static_cast<float>(s.pitch)};
  static_assert(kPropLastCommand == 6, "NavObservation::proprioception is filled in NavProprioception's order");
  for (double c : last) obs.proprioception.push_back(static_cast<float>(c));
  obs.angular_velocity = {static_cast<float>(s.wx), static_cast<float>(s.wy), static_cast<float>(s.wz)};
  obs.motion_estimate = tier.motion_estimate();
  Vec3 goal = task.goal;
  if (!subgoals_.empty()) {
    while (next_ + 1 < subgoals_.size() && (Vec2{s.x, s.y} - subgoals_[next_]).norm() < guide_radius_) ++next_;
    if (next_ + 1 < subgoals_.size()) {
      const Vec2 g = subgoals_[next_];
      goal = {g.x(), g.y(), tier.ground_at(g.x(), g.y())};
    }
  }
  obs.goal_body = goal_in_body(s, goal);
  // odometry: the pose in the episode's start frame
  const double c0 = std::cos(task.start.z()), s0 = std::sin(task.start.z());
  const double ox = s.x - task.start.x(), oy = s.y - task.start.y();
  obs.odom_x = c0 * ox + s0 * oy, obs.odom_y = -s0 * ox + c0 * oy;
  obs.odom_yaw = std::remainder(s.yaw - task.start.z(), 2 * kPi);
  return obs;
}

void EpisodeObserver::guide(const NavTask& task, double every, double radius) {
  subgoals_ = guide_subgoals(*world_.planner, task, every);
  next_ = 0;
  guide_radius_ = radius;
}

EpisodeRecord run_episode(const NavWorld& w, Navigator& nav, NavTier& tier, const NavTask& task, uint64_t run_seed,
                          const EvalConfig& config) {
  const Planner& planner = *w.planner;
  const NavNeeds needs = nav.needs();
  EpisodeRecord r;
  // a guided run is a diagnostic, not the method: its rows say so ("hipan-teacher+guide3")
  r.method = config.guide_every > 0 ? fmt::format("{}+guide{:g}", nav.name(), config.guide_every) : nav.name();
  r.family = w.family;
  r.tier = tier.name();
  r.world_seed = w.world_seed;
  r.run_seed = run_seed;
  r.task_id = task.id;
  r.band_lo = task.band[0], r.band_hi = task.band[1];
  r.shortest_path_m = task.shortest_path_m;
  r.straight_m = std::hypot(task.goal.x() - task.start.x(), task.goal.y() - task.start.y());
  const Posture nominal = planner.shape().nominal();
  tier.reset(task.start.x(), task.start.y(), task.start.z(), nominal, derive_seed(run_seed, static_cast<uint64_t>(task.id)));
  EpisodeStart start{task.start, {task.goal.x(), task.goal.y()}, derive_seed(run_seed, 1000003ull + task.id),
                     w.world.size};
  nav.reset(start);
  const double dt = tier.dt();
  const double limit = config.time_base + config.time_per_m * task.shortest_path_m;
  const int steps = static_cast<int>(std::ceil(limit / dt));
  // recording the joints keeps every step: the legs move too fast for 5 hz
  const auto* physics = config.record_joints ? dynamic_cast<const PhysicsTier*>(&tier) : nullptr;
  const int keep_every =
      physics != nullptr ? 1 : std::max(1, static_cast<int>(std::lround(1.0 / (config.trajectory_hz * dt))));
  EpisodeObserver observer(w, needs, config);
  if (config.guide_every > 0) observer.guide(task, config.guide_every, config.guide_radius);
  std::vector<uint8_t> flags;
  Command last{0, 0, 0, nominal.height, nominal.roll};
  auto sample = [&](double t, bool hit) {
    const TierState& s = tier.state();
    r.trajectory.push_back({static_cast<float>(t), static_cast<float>(s.x), static_cast<float>(s.y),
                            static_cast<float>(s.yaw), static_cast<float>(s.height), static_cast<float>(s.roll),
                            static_cast<uint8_t>(hit)});
    if (physics != nullptr) {
      TrajectorySample& p = r.trajectory.back();
      p.has_joints = true;
      p.pitch = static_cast<float>(s.pitch);
      const std::array<double, kNumJoints> q = physics->joint_positions();
      for (int j = 0; j < kNumJoints; ++j) p.joints[j] = static_cast<float>(q[j]);
    }
  };
  sample(0, false);
  int step = 0;
  bool success = false, fell = false;
  for (; step < steps; ++step) {
    const TierState& s = tier.state();
    last = nav.act(observer.observe(tier, task, step * dt, last));
    const double px = s.x, py = s.y;
    const CollisionRecord approach{static_cast<float>(step * dt), static_cast<float>(std::hypot(s.vx, s.vy)),
                                   static_cast<float>(s.height), static_cast<float>(s.roll), 0.0f};
    const TierStep done = tier.step(last);
    const bool onset = done.collided && (flags.empty() || !flags.back());
    flags.push_back(done.collided);
    if (onset) r.collision_log.push_back(approach);
    if (done.collided) {
      float& shove = r.collision_log.back().shove;
      shove = std::max(shove, static_cast<float>(std::hypot(done.shove_x, done.shove_y)));
    }
    r.path_length_m += std::hypot(tier.state().x - px, tier.state().y - py);
    const double t = (step + 1) * dt;
    if ((step + 1) % keep_every == 0) sample(t, done.collided);
    const bool reached =
        !done.fell && std::hypot(task.goal.x() - tier.state().x, task.goal.y() - tier.state().y) < config.success_radius;
    if (reached || done.fell) {
      success = reached, fell = done.fell;
      if (fell) r.fall_cause = done.fall_cause;
      ++step;
      if (step % keep_every != 0) sample(t, done.collided);
      break;
    }
  }
  r.success = success;
  r.fell = fell;
  r.timeout = !success && !fell;
  if (r.timeout) r.timeout_kind = classify_timeout(r.trajectory);
  r.time_s = step * dt;
  r.collisions = count_collisions(flags);
  r.spl = episode_spl(success, task.shortest_path_m, r.path_length_m);
  return r;
}

EpisodeRecord run_episode(const NavWorld& w, Navigator& nav, const NavTask& task, uint64_t run_seed,
                          const EvalConfig& config) {
  const std::unique_ptr<NavTier> tier = make_tier(w, config);
  return run_episode(w, nav, *tier, task, run_seed, config);
}

namespace {

const std::string kTrajectoryHeader =
    "method,world_seed,run_seed,task_id,t,x,y,yaw,h,roll,collision,pitch,"
    "q0,q1,q2,q3,q4,q5,q6,q7,q8,q9,q10,q11\n";
const std::string kOldTrajectoryHeader = "method,world_seed,run_seed,task_id,t,x,y,yaw,h,roll,collision";

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) f.push_back(cell);
  if (!line.empty() && line.back() == ',') f.emplace_back();  // a trailing empty cell
  return f;
}

const std::vector<std::string>& family_order() {
  static const std::vector<std::string> order{"corridor", "room", "complex-1", "complex-2"};
  return order;
}

std::vector<std::string> ordered_families(const std::vector<FamilySummary>& s) {
  std::vector<std::string> fams;
  for (const auto& f : family_order()) {
    for (const auto& x : s) {
      if (x.family == f && std::find(fams.begin(), fams.end(), f) == fams.end()) fams.push_back(f);
    }
  }
  for (const auto& x : s) {
    if (std::find(fams.begin(), fams.end(), x.family) == fams.end()) fams.push_back(x.family);
  }
  return fams;
}

}  // namespace

std::string summary_table(const std::vector<FamilySummary>& summaries) {
  const auto fams = ordered_families(summaries);
  // a row per method and tier: "bug (body)", "bug (physics)"
  auto row_of = [](const FamilySummary& s) { return fmt::format("{} ({})", s.method, s.tier); };
  std::vector<std::string> rows;
  for (const auto& s : summaries) {
    if (std::find(rows.begin(), rows.end(), row_of(s)) == rows.end()) rows.push_back(row_of(s));
  }
  std::string md = "| method (tier) |";
  for (const auto& f : fams) md += " " + f + " |";
  md += "\n|---|";
  for (size_t i = 0; i < fams.size(); ++i) md += "---|";
  md += "\n";
  for (const auto& row : rows) {
    md += "| " + row + " |";
    for (const auto& f : fams) {
      const FamilySummary* hit = nullptr;
      for (const auto& s : summaries) {
        if (row_of(s) == row && s.family == f) hit = &s;
      }
      md += hit ? fmt::format(" {:.1f} ± {:.1f} / {:.1f} ± {:.1f} |", hit->sr_mean, hit->sr_std, hit->spl_mean, hit->spl_std)
                : std::string(" – |");
    }
    md += "\n";
  }
  return md;
}

void require_evaluation_output(const fs::path& out) {
  if (fs::exists(out) && !(fs::is_directory(out) && (fs::is_empty(out) || fs::exists(out / "episodes.csv")))) {
    throw UsageError(fmt::format("{}: exists and is not an evaluation folder (no episodes.csv); not replaced",
                                 out.string()));
  }
  require_writable_output(out);
}

void write_evaluation(const std::vector<EpisodeRecord>& episodes, const fs::path& out, const std::string& response,
                      const nlohmann::json& run) {
  require_evaluation_output(out);
  FolderTransaction folder(out);  // a failure on the way removes the unfinished folder
  const fs::path dir = folder.path();
  fs::create_directories(dir / "trajectories");
  std::string csv =
      "method,family,world_seed,run_seed,task_id,band_lo,band_hi,success,timeout,fell,time_s,path_length_m,"
      "shortest_path_m,spl,collisions,tier,outcome,straight_m,timeout_kind,fall_cause,collision_log\n";
  std::map<std::string, std::string> traj;  // family -> csv
  for (const auto& e : episodes) {
    // a collision a field, t:speed:height:roll:shove, separated by ';'
    std::vector<std::string> log;
    for (const CollisionRecord& c : e.collision_log) {
      log.push_back(fmt::format("{:.1f}:{:.3f}:{:.3f}:{:.3f}:{:.3f}", c.t, c.speed, c.height, c.roll, c.shove));
    }
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{:.2f},{:.3f},{:.3f},{:.4f},{},{},{},{:.3f},{},{},{}\n", e.method,
                       e.family, e.world_seed, e.run_seed, e.task_id, e.band_lo, e.band_hi, int(e.success),
                       int(e.timeout), int(e.fell), e.time_s, e.path_length_m, e.shortest_path_m, e.spl, e.collisions,
                       e.tier, outcome_name(e.outcome()), e.straight_m, timeout_kind_name(e.timeout_kind), e.fall_cause,
                       fmt::join(log, ";"));
    std::string& t = traj[e.family];
    if (t.empty()) t = kTrajectoryHeader;
    for (const auto& s : e.trajectory) {
      t += fmt::format("{},{},{},{},{:.1f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{}", e.method, e.world_seed, e.run_seed,
                       e.task_id, s.t, s.x, s.y, s.yaw, s.height, s.roll, int(s.collision));
      // recorded joints: the pitch and the 12 positions follow; other rows leave them empty
      if (s.has_joints) {
        t += fmt::format(",{:.3f}", s.pitch);
        for (float q : s.joints) t += fmt::format(",{:.3f}", q);
      } else {
        t += std::string(13, ',');
      }
      t += "\n";
    }
  }
  write_file_atomic(dir / "episodes.csv", csv);
  for (const auto& [family, text] : traj) write_file_atomic(dir / "trajectories" / (family + ".csv"), text);
  const auto sums = summarize(episodes);
  nlohmann::json j;
  std::vector<std::string> tiers;
  for (const auto& e : episodes) {
    if (std::find(tiers.begin(), tiers.end(), e.tier) == tiers.end()) tiers.push_back(e.tier);
  }
  j["tier"] = tiers.size() == 1 ? tiers[0] : fmt::format("{}", fmt::join(tiers, "+"));
  j["response"] = response;
  for (const auto& s : sums) {
    nlohmann::json f{{"sr_mean", s.sr_mean},     {"sr_std", s.sr_std},       {"spl_mean", s.spl_mean},
                     {"spl_std", s.spl_std},     {"collisions_mean", s.collisions_mean},
                     {"fall_rate", s.fall_rate}, {"episodes", s.episodes},   {"seeds", s.seeds},
                     {"tier", s.tier}};
    j["methods"][s.method][s.family] = f;
  }
  if (j.contains("methods") && j["methods"].size() == 1) j["families"] = j["methods"].begin().value();
  j["diagnostics"] = diagnostics_json(episodes);  // SR by l / straight, time-outs by kind (issue #44)
  j["run"] = run;
  nlohmann::json inputs = nlohmann::json::object();
  for (const auto& [path, text] : ConfigReader::loaded_files()) inputs[path] = text;
  j["inputs"] = inputs;
  write_json_atomic(dir / "summary.json", j);
  write_file_atomic(dir / "table.md", fmt::format("SR (%) / SPL (x 100), mean ± std over run seeds; tier: {}; "
                                                  "body-tier response: {}\n\n{}",
                                                  j["tier"].get<std::string>(), response, summary_table(sums)) +
                                          "\nSR (%) by the detour a task needs (l / straight, episodes in brackets), and the "
                                          "time-outs by what they did in their second half (docs/navigation.md):\n\n" +
                                          diagnostics_table(episodes));
  folder.commit();  // the finished folder replaces the old one
}

std::vector<EpisodeRecord> read_episodes(const fs::path& dir) {
  const fs::path file = dir / "episodes.csv";
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot open (is this an `hipan eval nav` output directory?)");
  std::string line;
  std::getline(in, line);
  if (line.rfind("method,family,world_seed", 0) != 0) throw Error(file.string() + ": not an episodes.csv (header)");
  std::vector<EpisodeRecord> out;
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty()) continue;
    const std::vector<std::string> f = split_csv(line);
    // 15 fields before the tier existed (body-tier runs), 17 before the diagnostics, 19 before the
    // fall's cause, 20 before the collision log, 21 since
    if (f.size() != 15 && f.size() != 17 && f.size() != 19 && f.size() != 20 && f.size() != 21) {
      throw Error(fmt::format("{}: row {} has {} fields, expected 21 (or 20, 19, 17, 15 from before the collision log, the fall "
                              "causes, the diagnostics and the tiers)",
                              file.string(), row, f.size()));
    }
    try {
      EpisodeRecord e;
      e.method = f[0], e.family = f[1];
      e.world_seed = std::stoull(f[2]), e.run_seed = std::stoull(f[3]);
      e.task_id = std::stoi(f[4]);
      e.band_lo = std::stod(f[5]), e.band_hi = std::stod(f[6]);
      e.success = f[7] == "1", e.timeout = f[8] == "1", e.fell = f[9] == "1";
      e.time_s = std::stod(f[10]), e.path_length_m = std::stod(f[11]), e.shortest_path_m = std::stod(f[12]);
      e.spl = std::stod(f[13]);
      e.collisions = std::stoi(f[14]);
      if (f.size() >= 17) e.tier = f[15];
      if (f.size() >= 19) e.straight_m = std::stod(f[17]), e.timeout_kind = timeout_kind_from_name(f[18]);
      if (f.size() >= 20) e.fall_cause = f[19];
      if (f.size() == 21 && !f[20].empty()) {
        std::stringstream list(f[20]);
        for (std::string item; std::getline(list, item, ';');) {
          CollisionRecord c;
          if (std::sscanf(item.c_str(), "%f:%f:%f:%f:%f", &c.t, &c.speed, &c.height, &c.roll, &c.shove) != 5) {
            throw Error("collision_log");
          }
          e.collision_log.push_back(c);
        }
      }
      out.push_back(e);
    } catch (const std::exception&) {
      throw Error(fmt::format("{}: row {} has a malformed number", file.string(), row));
    }
  }
  return out;
}

std::string episode_line(const EpisodeRecord& e) {
  return fmt::format("{:<14} {:<7} SR {:3d} %  SPL {:5.1f}  time {:6.1f} s  path {:5.1f} m (shortest {:5.1f} m)  "
                     "collisions {}  ({})",
                     e.method, e.tier, e.success ? 100 : 0, 100 * e.spl, e.time_s, e.path_length_m, e.shortest_path_m,
                     e.collisions, outcome_name(e.outcome()));
}

std::vector<TrajectorySample> read_trajectory(const fs::path& dir, const std::string& family, int task_id,
                                              uint64_t run_seed, const std::string& method) {
  const fs::path file = dir / "trajectories" / (family + ".csv");
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot open");
  std::string line;
  std::getline(in, line);
  // 11 columns before the joints were recorded, 24 since (the last 13 empty unless recorded)
  if (line != kTrajectoryHeader.substr(0, kTrajectoryHeader.size() - 1) && line != kOldTrajectoryHeader) {
    throw Error(file.string() + ": not a trajectories file (header)");
  }
  std::vector<TrajectorySample> out;
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty()) continue;
    const std::vector<std::string> f = split_csv(line);
    if (f.size() != 11 && f.size() != 24) {
      throw Error(fmt::format("{}: row {} has {} fields, expected 24 (or 11 from before the joints)", file.string(),
                              row, f.size()));
    }
    try {
      if (std::stoi(f[3]) != task_id || std::stoull(f[2]) != run_seed || (!method.empty() && f[0] != method)) continue;
      TrajectorySample s{std::stof(f[4]), std::stof(f[5]), std::stof(f[6]), std::stof(f[7]),
                         std::stof(f[8]), std::stof(f[9]), static_cast<uint8_t>(f[10] == "1")};
      if (f.size() == 24 && !f[11].empty()) {
        s.has_joints = true;
        s.pitch = std::stof(f[11]);
        for (int j = 0; j < kNumJoints; ++j) s.joints[j] = std::stof(f[12 + j]);
      }
      out.push_back(s);
    } catch (const std::exception&) {
      throw Error(fmt::format("{}: row {} has a malformed number", file.string(), row));
    }
  }
  return out;
}

}  // namespace hipan
