#include "hipan/tasks/navigation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "hipan/core/error.h"
#include "hipan/core/parallel.h"
#include "hipan/robot/obs_layout.h"
#include "hipan/tier/body_tier.h"
#include "hipan/world/family.h"

namespace hipan {

namespace {

// where each block of the teacher's state lies (robot/obs_layout), for either teacher layout
struct TeacherSlices : HighLevelSlices {
  int map3d, map25d, visits, size;
  explicit TeacherSlices(const ObsLayout& l) : HighLevelSlices(l) {
    map3d = l.at("map3d").offset, map25d = l.at("map25d").offset;
    visits = l.has("visits25d") ? l.at("visits25d").offset : -1;
    size = l.size();
  }
};
const TeacherSlices& slices(const ObsLayout* layout) {
  static const TeacherSlices plain(navigation_teacher_layout()), with_visits(navigation_teacher_visits_layout());
  return layout == &navigation_teacher_visits_layout() ? with_visits : plain;
}

// level buckets of the log: 1, 2-3, 4-7, 8-15, 16+
constexpr int kLevelBuckets = 5;
int level_bucket(int level) {
  int b = 0;
  while (b + 1 < kLevelBuckets && level >= (2 << b)) ++b;
  return b;
}
const char* bucket_name(int b) {
  static const char* names[kLevelBuckets] = {"1", "2-3", "4-7", "8-15", "16+"};
  return names[b];
}

constexpr double kLogDecay = 0.99;  // per step, for the running means of the log

}  // namespace

NavigationConfig NavigationConfig::from_config(const ConfigReader& c) {
  NavigationConfig n;
  n.family = c.get_string("family", n.family);
  if (c.has("world_seeds")) {
    for (double s : c.get_doubles("world_seeds", {})) {
      if (s < 0 || s != std::floor(s)) c.fail("world_seeds", "a list of non-negative integer seeds");
      n.world_seeds.push_back(static_cast<uint64_t>(s));
    }
  }
  if (c.has("bands")) {
    n.bands.clear();
    const std::vector<double> b = c.get_doubles("bands", {});
    if (b.empty() || b.size() % 2 != 0) c.fail("bands", "a flat list of [lo, hi] pairs in metres, e.g. [2, 10, 10, 20]");
    for (size_t i = 0; i < b.size(); i += 2) {
      if (!(b[i] >= 0 && b[i + 1] > b[i])) c.fail("bands", "pairs with 0 <= lo < hi");
      n.bands.push_back({b[i], b[i + 1]});
    }
  }
  n.problems_per_band = static_cast<int>(c.get_int("problems_per_band", n.problems_per_band));
  if (n.problems_per_band < 1) c.fail("problems_per_band", "a positive integer");
  if (c.has("problem_draw")) {
    const ConfigReader d = c.child("problem_draw");
    n.detour_above = d.get_positive("detour_above", n.detour_above);
    n.detour_weight = d.get_positive("detour_weight", n.detour_weight);
  }
  if (c.has("body")) n.body = BodyConfig::from_config(c.child("body"));
  n.response_file = c.get_string("response_file", n.response_file);
  n.response_randomisation = c.get_nonnegative("response_randomisation", n.response_randomisation);
  if (n.response_randomisation >= 1) c.fail("response_randomisation", "a fraction in [0, 1)");
  n.time_base = c.get_positive("time_base", n.time_base);
  n.time_per_m = c.get_nonnegative("time_per_m", n.time_per_m);
  const std::string per = c.get_string("time_per_m_of", n.time_from_shortest ? "shortest_path" : "gvd_path");
  if (per != "shortest_path" && per != "gvd_path") c.fail("time_per_m_of", "shortest_path (l, as the evaluation) or gvd_path");
  n.time_from_shortest = per == "shortest_path";
  n.desired_speed = c.get_range("desired_speed", n.desired_speed);
  n.command_ranges = read_command_ranges(c, n.command_ranges);
  if (c.has("rewards")) n.rewards = NavRewardConfig::from_config(c.child("rewards"));
  if (c.has("curriculum")) n.curriculum = PathCurriculumConfig::from_config(c.child("curriculum"));
  n.count_cell = c.get_positive("count_cell", n.count_cell);
  n.visit_channel = c.get_bool("visit_channel", n.visit_channel);
  const std::string scope = c.get_string("count_scope", n.count_per_problem ? "problem" : "episode");
  if (scope != "episode" && scope != "problem") c.fail("count_scope", "episode or problem");
  n.count_per_problem = scope == "problem";
  n.posture_cost_measured = c.get_bool("posture_cost_measured", n.posture_cost_measured);
  n.posture_cost_height = c.get_nonnegative("posture_cost_height", n.posture_cost_height);
  n.posture_cost_roll = c.get_nonnegative("posture_cost_roll", n.posture_cost_roll);
  if (c.has("student")) n.student = NavStudentObsConfig::from_config(c.child("student"));
  if (c.has("physics")) n.physics = NavPhysicsConfig::from_config(c.child("physics"));
  if (c.has("proprio_noise")) {
    const ConfigReader pn = c.child("proprio_noise");
    const double rp = pn.get_nonnegative("roll_pitch", 0.0);
    const std::vector<double> w = pn.get_doubles("angular_velocity", {0, 0, 0});
    const std::vector<double> v = pn.get_doubles("linear_velocity", {0, 0, 0});
    auto check = [&](const std::vector<double>& x, const char* key, const char* unit) {
      if (x.size() != 3 || *std::min_element(x.begin(), x.end()) < 0) {
        pn.fail(key, std::string("three non-negative standard deviations (x, y, z; ") + unit + ")");
      }
    };
    check(w, "angular_velocity", "rad/s");
    check(v, "linear_velocity", "m/s");
    n.proprio_noise = {rp, rp, w[0], w[1], w[2], v[0], v[1], v[2]};
  }
  return n;
}

NavStudentObsConfig NavStudentObsConfig::from_config(const ConfigReader& c) {
  NavStudentObsConfig s;
  s.enabled = c.get_bool("enabled", s.enabled);
  const std::vector<double> d = c.get_doubles("depth", {static_cast<double>(s.depth_height), static_cast<double>(s.depth_width)});
  if (d.size() != 2 || d[0] < 8 || d[1] < 8 || d[0] != std::floor(d[0]) || d[1] != std::floor(d[1])) {
    c.fail("depth", "[height, width] of the policy's depth input in pixels, each at least 8");
  }
  s.depth_height = static_cast<int>(d[0]), s.depth_width = static_cast<int>(d[1]);
  s.augment = c.get_bool("augment", s.augment);
  s.sense_file = c.get_string("sense_file", s.sense_file);
  if (c.has("motion_noise")) {
    throw UsageError(c.where("motion_noise") + ": x_m_hat's error is the response file's motion_estimate.error now "
                                                "(models/lowlevel/response.yaml; issue #43), read by training and "
                                                "evaluation alike: remove the field");
  }
  return s;
}

NavPhysicsConfig NavPhysicsConfig::from_config(const ConfigReader& c) {
  NavPhysicsConfig p;
  p.share = c.get_nonnegative("share", p.share);
  if (p.share > 1) c.fail("share", "a fraction of the robots in [0, 1]");
  p.controller_batch = static_cast<int>(c.get_int("controller_batch", p.controller_batch));
  if (p.controller_batch < 1) c.fail("controller_batch", "a positive count of robots a pass of the low-level student");
  p.tier.read(c);
  return p;
}

ResponseModel randomize_response(const ResponseModel& base, double r, double nominal_height, Rng& rng) {
  ResponseModel m = base;
  if (r <= 0) return m;
  for (int k = 0; k < kNumCommands; ++k) {
    ChannelResponse& ch = m.channels[k];
    const double f_delay = rng.uniform(1 - r, 1 + r), f_tau = rng.uniform(1 - r, 1 + r);
    const double f_gain = rng.uniform(1 - r, 1 + r), f_noise = rng.uniform(1 - r, 1 + r);
    for (ResponsePoint& p : ch.points) {
      p.delay *= f_delay, p.tau *= f_tau, p.gain *= f_gain, p.noise *= f_noise;
    }
    // the posture reach: the lowest height and the largest roll come closer to the nominal
    if (k == 3) ch.range[0] += (nominal_height - ch.range[0]) * rng.uniform(0, r);
    if (k == 4) {
      const double shrink = 1 - rng.uniform(0, r);
      ch.range = {ch.range[0] * shrink, ch.range[1] * shrink};
    }
  }
  // the fall hazard, when measured (drawn only then: older response files keep their streams)
  if (!m.posture.empty()) {
    const double f_falls = rng.uniform(1 - r, 1 + r);
    for (double& rate : m.posture.fall_rate) rate *= f_falls;
    for (double& rate : m.roll_rate.fall_rate) rate *= f_falls;
  }
  return m;
}

NavigationEnv::NavigationEnv(const NavigationConfig& config, int num_envs, uint64_t seed)
    : config_(config), command_map_(CommandMap::of(config.command_ranges)) {
  if (num_envs < 1) throw UsageError("navigation: num_envs must be positive");
  config_.rewards.dt = config_.body.dt;  // the rewards' dt is the policy step, whatever the config says
  const LocalMapsConfig& mc = config_.maps;
  teacher_layout_ = &navigation_teacher_layout(config_.visit_channel);
  const ObsLayout& layout = *teacher_layout_;
  if (mc.map3d_size() != layout.at("map3d").size || mc.map25d_size() != layout.at("map25d").size) {
    throw UsageError(fmt::format("navigation: the local maps ({} and {} cells) do not match the teacher's layout "
                                 "(M_3D 14 x 11 x 11, M_2.5D 31 x 21)",
                                 mc.map3d_size(), mc.map25d_size()));
  }
  if (config_.response_file.empty()) {
    response_ = default_response();
  } else {
    if (!ConfigReader::exists(config_.response_file)) {
      throw UsageError(fmt::format("navigation: response_file '{}' does not exist (a hipan-response/1 file from "
                                   "`hipan eval locomotion --calibrate`)",
                                   config_.response_file));
    }
    response_ = ResponseModel::load(config_.response_file);
  }
  // the worlds and their problems, built side by side (each slot written by one task)
  const bool given = !config_.worlds.empty();
  FamilyConfig family;
  std::vector<uint64_t> seeds;
  if (given) {
    for (const World& w : config_.worlds) seeds.push_back(w.seed);
    config_.family = config_.worlds.front().family;
  } else {
    family = load_family(config_.family);
    seeds = config_.world_seeds.empty() ? family.training_seeds : config_.world_seeds;
    if (seeds.empty()) seeds.push_back(family.benchmark_seed);
  }
  worlds_.resize(seeds.size());
  std::vector<std::string> errors(seeds.size());
  // the robot the problems are planned for: this low level's measured reach (issue #17)
  const PlannerConfig planner_config = reach_planner_config(response_.posture);
  parallel_for(static_cast<int64_t>(seeds.size()), [&](int64_t w) {
    NavTrainingWorld& tw = worlds_[w];
    tw.seed = seeds[w];
    try {
      tw.world = given ? config_.worlds[w] : generate_world(family, tw.seed);
      tw.planner = std::make_unique<Planner>(tw.world, planner_config);
      tw.body = std::make_unique<BodyWorld>(tw.planner->maps(), tw.planner->shape());
      if (tw.planner->standing_cells().empty()) {
        errors[w] = fmt::format("world seed {} has no standing space for a start or goal", tw.seed);
        return;
      }
      TaskSamplerConfig tc;
      tc.bands = config_.bands;
      tc.per_band = config_.problems_per_band;
      const TaskSet tasks = sample_tasks(*tw.planner, tc, derive_seed(tw.seed, 0x7a5c));
      for (const NavTask& t : tasks.tasks) {
        const Vec2 from{t.start.x(), t.start.y()}, to{t.goal.x(), t.goal.y()};
        const PlannedPath path = tw.planner->gvd_path(from, to);
        if (!path.found || path.points.size() < 2) continue;
        // the detour as the evaluation measures it: the shortest feasible path over the straight line
        const double straight = std::max((to - from).norm(), 1e-6);
        tw.problems.push_back({t.start, to, path.points, path.length, t.shortest_path_m / straight,
                                t.shortest_path_m});
      }
      double total = 0;
      for (const NavProblem& p : tw.problems) {
        total += p.detour > config_.detour_above ? config_.detour_weight : 1.0;
        tw.draw_weights.push_back(total);
      }
      if (tw.problems.empty()) errors[w] = fmt::format("world seed {}: no problem has a path", tw.seed);
    } catch (const std::exception& e) {
      errors[w] = fmt::format("world seed {}: {}", tw.seed, e.what());
    }
  });
  for (const std::string& e : errors) {
    if (!e.empty()) throw UsageError(fmt::format("navigation: family '{}': {}", config_.family, e));
  }
  if (config_.student.enabled) {
    // the student's roll-outs: the teacher labels them from the maps and the final goal, as in its
    // evaluation (issue #21), so no sub-goals
    if (config_.curriculum.enabled) {
      throw UsageError("navigation: student.enabled needs curriculum.enabled: false (the teacher labels the "
                       "student's roll-outs from the final goal, without sub-goals)");
    }
    const std::filesystem::path file =
        config_.student.sense_file.empty() ? config_dir() / "sense.yaml" : std::filesystem::path(config_.student.sense_file);
    sense_ = SenseConfig::load(file);
    sense_.preprocess.clip = sense_.camera.clip;
    sense_.preprocess.out_height = config_.student.depth_height;
    sense_.preprocess.out_width = config_.student.depth_width;
    student_layout_ = navigation_student_layout(config_.student.depth_height, config_.student.depth_width);
    student_slices_ = HighLevelSlices(student_layout_);
    for (const NavTrainingWorld& w : worlds_) renderers_.push_back(std::make_unique<DepthRenderer>(w.world, sense_.camera));
  }
  // the physics-tier robots, spread evenly over the indices (robot i when floor((i + 1) share) steps up)
  const double share = config_.physics.share;
  const auto on_physics = [&](int i) { return std::floor((i + 1) * share) > std::floor(i * share); };
  for (int i = 0; i < num_envs; ++i) physics_robots_ += on_physics(i);
  if (physics_robots_ > 0) {
    // after worlds_ is complete: a physics world holds a reference to its world
    for (NavTrainingWorld& w : worlds_) w.physics = std::make_unique<PhysicsWorld>(w.world, config_.physics.tier);
    const double tier_dt = worlds_.front().physics->dt();
    if (std::abs(tier_dt - config_.body.dt) > 1e-9) {
      throw UsageError(fmt::format("navigation: the physics tier's step is {} s, body.dt {} s: they must agree",
                                   tier_dt, config_.body.dt));
    }
  }
  const Vec2 size = worlds_.front().world.size;
  robots_.reserve(num_envs);
  for (int i = 0; i < num_envs; ++i) {
    Robot r;
    r.rng = Rng(derive_seed(seed, static_cast<uint64_t>(i)), 0x6e6176);
    r.visits = VisitCounts(size, config_.count_cell);
    r.physics = on_physics(i);
    robots_.push_back(std::move(r));
  }
  for (Robot& r : robots_) {
    draw_problem(r);
    start_episode(r);
  }
  level_success_.assign(kLevelBuckets, 0);
  level_episodes_.assign(kLevelBuckets, 0);
  log_.terms.resize(num_envs);
  log_.hits.assign(num_envs, 0), log_.ended.assign(num_envs, 0), log_.succeeded.assign(num_envs, 0);
  log_.fresh_problem.assign(num_envs, 0), log_.ended_level.assign(num_envs, 0), log_.fell.assign(num_envs, 0);
}

const ObsLayout& NavigationEnv::obs_layout() const {
  return config_.student.enabled ? student_layout_ : *teacher_layout_;
}

const ObsLayout& NavigationEnv::critic_layout() const { return *teacher_layout_; }

const NavProblem& NavigationEnv::problem(int i) const {
  return worlds_[robots_[i].world].problems[robots_[i].problem];
}

void NavigationEnv::set_problem(int i, int world, int p) {
  Robot& r = robots_.at(i);
  require(world >= 0 && world < static_cast<int>(worlds_.size()), "set_problem", "world out of range");
  require(p >= 0 && p < static_cast<int>(worlds_[world].problems.size()), "set_problem", "problem out of range");
  r.world = world, r.problem = p;
  r.pgcl.failures = r.pgcl.final_successes = 0;
  clear_counts(r);
  start_episode(r);
}

int NavigationEnv::visits(int i) const {
  const Robot& r = robots_.at(i);
  const TierState& s = r.tier->state();
  return r.visits.at(s.x, s.y);
}

const BodyState& NavigationEnv::body_state(int i) const {
  const Robot& r = robots_.at(i);
  require(!r.physics, "body_state", "robot on the physics tier (tier_state)");
  return static_cast<const BodyTier&>(*r.tier).body().state();
}

void NavigationEnv::clear_counts(Robot& r) const { r.visits.clear(); }

void NavigationEnv::draw_problem(Robot& r) {
  r.world = static_cast<int>(r.rng.uniform_int(static_cast<uint64_t>(worlds_.size())));
  const NavTrainingWorld& w = worlds_[r.world];
  if (config_.detour_weight == 1.0) {
    r.problem = static_cast<int>(r.rng.uniform_int(static_cast<uint64_t>(w.problems.size())));
  } else {
    const double u = r.rng.uniform(0.0, w.draw_weights.back());
    const auto it = std::upper_bound(w.draw_weights.begin(), w.draw_weights.end(), u);
    r.problem = static_cast<int>(std::min<size_t>(it - w.draw_weights.begin(), w.problems.size() - 1));
  }
  begin_problem(config_.curriculum, r.pgcl);
  if (config_.count_per_problem) clear_counts(r);
}

void NavigationEnv::start_episode(Robot& r) {
  const NavTrainingWorld& w = worlds_[r.world];
  const NavProblem& p = w.problems[r.problem];
  const Posture nominal = w.planner->shape().nominal();
  if (r.physics) {
    // a fresh robot in this world's scene; the low level's own response, no randomisation of it
    r.tier = std::make_unique<PhysicsTier>(*w.physics);
  } else {
    r.tier = std::make_unique<BodyTier>(
        *w.body, randomize_response(response_, config_.response_randomisation, nominal.height, r.rng), config_.body);
  }
  r.tier->reset(p.start.x(), p.start.y(), p.start.z(), nominal, r.rng.next_u64());
  begin_episode(config_.curriculum, p.path, r.pgcl);
  if (config_.rewards.progress_geodesic && (r.potential_world != r.world || r.potential_problem != r.problem)) {
    r.potential = w.planner->cost_to_go(p.goal);  // one dijkstra a new problem (~5 ms)
    r.potential_world = r.world, r.potential_problem = r.problem;
  }
  // the episode starts at rest: c_{t-1} is a stand in the posture the robot is in (as the navigators have it)
  r.c1 = r.c2 = stand_command(r.tier->state());
  r.v_des = r.rng.uniform(config_.desired_speed[0], config_.desired_speed[1]);
  r.step = 0;
  const double metres = config_.time_from_shortest ? p.shortest : p.length;
  r.max_steps = std::max(1, static_cast<int>(std::ceil((config_.time_base + config_.time_per_m * metres) /
                                                        config_.body.dt)));
  if (!config_.count_per_problem) clear_counts(r);
  if (config_.student.enabled) {
    r.jitter = config_.student.augment ? draw_camera_jitter(sense_.augment, r.rng) : CameraJitter{};
  }
  if (config_.student.enabled || config_.has_proprio_noise()) r.noise_seed = r.rng.next_u64();
}

void NavigationEnv::reset(const std::vector<int>& ids) {
  for (int i : ids) start_episode(robots_.at(i));
}

HighLevelInput NavigationEnv::high_level_input(const Robot& r) const {
  HighLevelInput in;
  in.state = r.tier->state();
  in.previous = r.c1;
  const Vec2 g = observed_subgoal(r.pgcl);
  in.goal_body = goal_in_body(in.state, {g.x(), g.y(), r.tier->ground_at(g.x(), g.y())});
  in.motion = true_motion_state(in.state);
  return in;
}

void NavigationEnv::add_proprio_noise(const Robot& r, const HighLevelSlices& sl, float* out) const {
  if (!config_.has_proprio_noise() || r.physics) return;  // the physics tier's trunk shakes of itself
  const auto& pn = config_.proprio_noise;
  // this step's own stream (observe stays a pure read; the teacher's and the student's slots alike):
  // roll, pitch, w (3), v (3)
  Rng rng(derive_seed(r.noise_seed, static_cast<uint64_t>(r.step)), 0x70726f);
  float* slot[8] = {&out[sl.roll_pitch], &out[sl.roll_pitch + 1], &out[sl.angular],  &out[sl.angular + 1],
                    &out[sl.angular + 2], &out[sl.velocity],      &out[sl.velocity + 1], &out[sl.velocity + 2]};
  for (int k = 0; k < 8; ++k) *slot[k] += static_cast<float>(pn[k] * rng.normal());
}

void NavigationEnv::write_obs(const Robot& r, float* out) const {
  const TeacherSlices& sl = slices(teacher_layout_);
  const TierState& s = r.tier->state();
  const NavTrainingWorld& w = worlds_[r.world];
  const PlanarPose pose{s.x, s.y, s.yaw};
  crop_local_maps(w.planner->maps(), config_.maps, pose, out + sl.map3d, out + sl.map25d);
  float* visits = sl.visits >= 0 ? out + sl.visits : nullptr;
  if (visits) r.visits.crop(config_.maps, pose, visits);
  write_teacher_state(high_level_input(r), out + sl.map3d, out + sl.map25d, visits, out);
  add_proprio_noise(r, sl, out);
}

void NavigationEnv::write_student_obs(const Robot& r, float* out) const {
  const NavStudentObsConfig& sc = config_.student;
  const TierState& s = r.tier->state();
  // the depth image from the camera on the trunk (the episode's mount offset), normalised and resized
  BasePose base;
  base.position = {s.x, s.y, s.z};
  base.roll = s.roll, base.pitch = s.pitch, base.yaw = s.yaw;
  const DepthRenderer& renderer = *renderers_[r.world];
  std::vector<float> metres(static_cast<size_t>(renderer.pixels())), image;
  renderer.render(camera_pose(sense_.camera, base, r.jitter.offset, r.jitter.pitch), metres.data());
  preprocess_depth(sense_.preprocess, metres.data(), sense_.camera.width, sense_.camera.height, image);
  // this step's noise stream: the episode's seed and the step (observe stays a pure read)
  Rng rng(derive_seed(r.noise_seed, static_cast<uint64_t>(r.step)), 0x6f6273);
  if (sc.augment) augment_depth(sense_.augment, sc.depth_width, sc.depth_height, image.data(), rng);
  // o_p^H, x_m_hat (the tier's: the low level's estimator, or the body tier's noisy x_m) and the goal
  HighLevelInput in = high_level_input(r);
  const std::array<float, 5> e = r.tier->motion_estimate();
  std::copy(e.begin(), e.end(), in.motion.begin());
  hipan::write_student_obs(student_slices_, in, image.data(), out);
  add_proprio_noise(r, student_slices_, out);
}

void NavigationEnv::observe(float* obs, float* critic) const {
  const int d = slices(teacher_layout_).size;
  if (config_.student.enabled) {
    const int ds = student_layout_.size();
    parallel_for(num_envs(), [&](int64_t i) {
      write_obs(robots_[i], critic + i * d);
      write_student_obs(robots_[i], obs + i * ds);
    });
    return;
  }
  parallel_for(num_envs(), [&](int64_t i) {
    write_obs(robots_[i], obs + i * d);
  }, 8);
  std::copy(obs, obs + static_cast<size_t>(num_envs()) * d, critic);
}

void NavigationEnv::step(const float* actions, StepResult& out) {
  const int N = num_envs(), d = slices(teacher_layout_).size;
  out.rewards.assign(N, 0.0f);
  out.terminated.assign(N, 0);
  out.truncated.assign(N, 0);
  out.final_critic_obs.resize(static_cast<size_t>(N) * d);
  std::fill(log_.ended.begin(), log_.ended.end(), 0);
  std::vector<PreStep> pre(N);
  parallel_for(N, [&](int64_t i) { pre[i] = pre_step(static_cast<int>(i), actions + i * kNumCommands); }, 64);
  // the physics-tier robots step together: the low-level student batched over them (issue #46)
  std::vector<TierStep> ts(N);
  if (physics_robots_ > 0) {
    std::vector<PhysicsTier*> tiers;
    std::vector<Command> commands;
    std::vector<int> ids;
    for (int i = 0; i < N; ++i) {
      if (!robots_[i].physics) continue;
      tiers.push_back(static_cast<PhysicsTier*>(robots_[i].tier.get()));
      commands.push_back(pre[i].command), ids.push_back(i);
    }
    const std::vector<TierStep> stepped = PhysicsTier::step_batch(tiers, commands, config_.physics.controller_batch);
    for (size_t k = 0; k < ids.size(); ++k) ts[ids[k]] = stepped[k];
  }
  parallel_for(N, [&](int64_t i64) {
    const int i = static_cast<int>(i64);
    if (!robots_[i].physics) ts[i] = robots_[i].tier->step(pre[i].command);
    const NavStep st = step_state(i, pre[i], ts[i]);
    const NavReward rw = navigation_reward(st, config_.rewards);
    out.rewards[i] = static_cast<float>(rw.total);
    log_.terms[i] = rw.terms;
    log_.hits[i] = st.collision;
    log_.fell[i] = st.fell;
    end_of_step(i, st, out);
  }, 8);
  log_step(out);
}

double NavigationEnv::progress_distance(const Robot& r, Vec2 p, Vec2 observed) const {
  return config_.rewards.progress_geodesic ? r.potential.at(p) : (p - observed).norm();
}

NavigationEnv::PreStep NavigationEnv::pre_step(int i, const float* action) const {
  const Robot& r = robots_[i];
  PreStep pre;
  pre.command = command_from_action(action, command_map_, &pre.beyond);
  pre.observed = observed_subgoal(r.pgcl);
  const TierState& s = r.tier->state();
  pre.before = progress_distance(r, {s.x, s.y}, pre.observed);
  return pre;
}

NavStep NavigationEnv::step_state(int i, const PreStep& pre, const TierStep& ts) {
  Robot& r = robots_[i];
  const Command& c = pre.command;
  const bool beyond = pre.beyond;
  const Vec2 observed = pre.observed;
  const double before = pre.before;
  const TierState& s = r.tier->state();
  const Vec2 p{s.x, s.y};  // s is the tier's state, now after the step
  const bool reached = reach_subgoal(config_.curriculum, p, r.pgcl);
  // the state count (SPEC §5 IR): this step's visit included
  const int eta = r.visits.add(s.x, s.y);
  NavStep st;
  st.subgoal_reached = reached;
  st.subgoal_distance_before = before;
  st.subgoal_distance = progress_distance(r, p, observed);
  if (!std::isfinite(before) || !std::isfinite(st.subgoal_distance)) {
    // off the planner's graph (a cell no posture fits at the robot's margin): no progress either way
    st.subgoal_distance_before = st.subgoal_distance = 0;
  }
  st.visits = eta;
  st.v_des = r.v_des;
  st.approach_distance = (p - observed).norm();
  st.cmd = c, st.cmd_prev = r.c1, st.cmd_prev2 = r.c2;
  st.achieved = {s.vx, s.vy, s.wz, s.height, s.roll};
  st.vz = s.vz, st.roll_rate = s.wx, st.pitch_rate = s.wy;
  if (std::isfinite(ts.joint_deviation_sq)) {
    st.joint_deviation_sq = ts.joint_deviation_sq;  // the physics tier's real joints (SPEC §5; issue #46)
  } else if (config_.posture_cost_measured && !response_.posture.empty()) {
    st.joint_deviation_sq = response_.posture.deviation(s.height, s.roll);
  } else {
    const double dh = s.height - worlds_[r.world].planner->shape().nominal().height;
    st.joint_deviation_sq = config_.posture_cost_height * dh * dh + config_.posture_cost_roll * s.roll * s.roll;
  }
  st.beyond_limit = beyond, st.collision = ts.collided;
  // a fall (the tier's: the body tier's measured hazard, or mujoco's) ends the episode as a failure,
  // like a time-out for the curriculum but terminal for the return
  st.fell = !reached_goal(r.pgcl) && ts.fell;
  r.c2 = r.c1, r.c1 = c;
  ++r.step;
  return st;
}

void NavigationEnv::end_of_step(int i, const NavStep& st, StepResult& out) {
  Robot& r = robots_[i];
  const int d = slices(teacher_layout_).size;
  const bool success = reached_goal(r.pgcl);
  const bool timeout = !success && !st.fell && r.step >= r.max_steps;
  log_.fresh_problem[i] = 0;
  if (!success && !timeout && !st.fell) return;
  if (timeout) {
    out.truncated[i] = 1;
    write_obs(r, out.final_critic_obs.data() + static_cast<size_t>(i) * d);
  } else {
    out.terminated[i] = 1;
  }
  log_.ended[i] = 1, log_.succeeded[i] = success, log_.ended_level[i] = r.pgcl.level;
  const EpisodeOutcome o = end_episode(config_.curriculum, success, problem(i).length, r.pgcl);
  if (o.new_problem) draw_problem(r), log_.fresh_problem[i] = 1;
  start_episode(r);
}

void NavigationEnv::log_step(StepResult& out) {
  const int N = num_envs();
  const StepLog& log = log_;
  // the log: running means per step, decayed episode counts
  auto ema = [&](const std::string& key, double value) {
    auto [it, fresh] = stats_.try_emplace(key, value);
    if (!fresh) it->second = kLogDecay * it->second + (1 - kLogDecay) * value;
  };
  const auto& names = navigation_term_names();
  for (int k = 0; k < kNumNavTerms; ++k) {
    double m = 0;
    for (int i = 0; i < N; ++i) m += log.terms[i][k];
    ema(std::string("reward/") + names[k], m / N);
  }
  double coll = 0, falls = 0;
  for (int i = 0; i < N; ++i) coll += log.hits[i], falls += log.fell[i];
  ema("nav/collision_rate", coll / N);
  ema("nav/fall_rate", falls / N);  // falls per robot-step
  for (int b = 0; b < kLevelBuckets; ++b) level_success_[b] *= kLogDecay, level_episodes_[b] *= kLogDecay;
  double ends = 0, wins = 0;
  for (int i = 0; i < N; ++i) {
    if (!log.ended[i]) continue;
    ++episodes_, ends += 1;
    new_problems_ += log.fresh_problem[i];
    if (log.succeeded[i]) ++successes_, wins += 1;
    const int b = level_bucket(log.ended_level[i]);
    level_episodes_[b] += 1, level_success_[b] += log.succeeded[i];
  }
  const auto decayed = [&](const std::string& key, double add) {
    double& v = stats_[key];
    v = kLogDecay * v + add;
    return v;
  };
  const double s_ep = decayed("_episodes", ends), s_win = decayed("_wins", wins);
  double physics_success = 0;
  if (physics_robots_ > 0) {
    // the physics-tier robots' own arrivals and falls (the gap between the tiers, issue #21)
    double p_ends = 0, p_wins = 0, p_falls = 0;
    for (int i = 0; i < N; ++i) {
      if (!robots_[i].physics) continue;
      p_falls += log.fell[i];
      if (log.ended[i]) p_ends += 1, p_wins += log.succeeded[i];
    }
    const double p_ep = decayed("_physics_episodes", p_ends), p_win = decayed("_physics_wins", p_wins);
    ema("nav/fall_rate_physics", p_falls / physics_robots_);
    physics_success = p_ep > 0 ? p_win / p_ep : 0.0;
  }
  std::array<double, kLevelBuckets> hist{};
  double level = 0, spacing = 0, final_share = 0, detour_share = 0;
  for (int i = 0; i < N; ++i) {
    const Robot& r = robots_[i];
    detour_share += problem(i).detour > config_.detour_above;
    hist[level_bucket(r.pgcl.level)] += 1.0 / N;
    level += r.pgcl.level;
    spacing += subgoal_spacing(config_.curriculum, r.pgcl.level);
    final_share += at_final_level(config_.curriculum, r.pgcl.level, problem(i).length);
  }
  out.extras.clear();
  for (const auto& [k, v] : stats_) {
    if (k[0] != '_') out.extras[k] = v;
  }
  out.extras["nav/success_rate"] = s_ep > 0 ? s_win / s_ep : 0.0;
  if (physics_robots_ > 0) out.extras["nav/success_rate_physics"] = physics_success;
  out.extras["curriculum"] = level / N;
  out.extras["pgcl/level_mean"] = level / N;
  out.extras["pgcl/spacing_mean"] = spacing / N;
  out.extras["pgcl/final_share"] = final_share / N;
  out.extras["pgcl/detour_share"] = detour_share / N;  // robots on a problem over detour_above
  for (int b = 0; b < kLevelBuckets; ++b) {
    out.extras[fmt::format("pgcl/robots_level_{}", bucket_name(b))] = hist[b];
    out.extras[fmt::format("pgcl/success_level_{}", bucket_name(b))] =
        level_episodes_[b] > 1e-9 ? level_success_[b] / level_episodes_[b] : 0.0;
  }
  out.extras["pgcl/new_problems"] = static_cast<double>(new_problems_);
}

std::string NavigationEnv::save_state() const {
  nlohmann::json j;
  nlohmann::json robots = nlohmann::json::array();
  for (const Robot& r : robots_) {
    robots.push_back({{"rng", r.rng.state()},
                      {"world", r.world},
                      {"problem", r.problem},
                      {"level", r.pgcl.level},
                      {"final_successes", r.pgcl.final_successes},
                      {"failures", r.pgcl.failures}});
  }
  j["robots"] = robots;
  j["episodes"] = episodes_;
  j["successes"] = successes_;
  j["stats"] = stats_;
  j["level_success"] = level_success_;
  j["level_episodes"] = level_episodes_;
  return j.dump();
}

void NavigationEnv::load_state(const std::string& state) {
  try {
    const nlohmann::json j = nlohmann::json::parse(state);
    const auto& robots = j.at("robots");
    if (robots.size() != robots_.size()) {
      throw Error(fmt::format("navigation: the saved state has {} robots, this env {}", robots.size(), robots_.size()));
    }
    for (size_t i = 0; i < robots_.size(); ++i) {
      Robot& r = robots_[i];
      const auto& s = robots[i];
      r.rng.set_state(s.at("rng").get<std::array<uint64_t, 4>>());
      r.world = s.at("world").get<int>(), r.problem = s.at("problem").get<int>();
      if (r.world < 0 || r.world >= static_cast<int>(worlds_.size()) || r.problem < 0 ||
          r.problem >= static_cast<int>(worlds_[r.world].problems.size())) {
        throw Error("navigation: the saved state names a world or problem this env does not have");
      }
      r.pgcl.level = s.at("level").get<int>();
      r.pgcl.final_successes = s.at("final_successes").get<int>();
      r.pgcl.failures = s.at("failures").get<int>();
      clear_counts(r);
      start_episode(r);
    }
    episodes_ = j.at("episodes").get<int64_t>();
    successes_ = j.at("successes").get<int64_t>();
    stats_ = j.at("stats").get<std::map<std::string, double>>();
    level_success_ = j.at("level_success").get<std::vector<double>>();
    level_episodes_ = j.at("level_episodes").get<std::vector<double>>();
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("navigation: corrupted env state (") + e.what() + ")");
  }
}

std::map<std::string, std::string> NavigationEnv::metadata() const {
  nlohmann::json centre = nlohmann::json::array(), half = nlohmann::json::array();
  for (int k = 0; k < kNumCommands; ++k) centre.push_back(command_map_.centre[k]), half.push_back(command_map_.half_width[k]);
  std::vector<uint64_t> seeds;
  for (const auto& w : worlds_) seeds.push_back(w.seed);
  std::map<std::string, std::string> md = {{"navigation", nlohmann::json({{"family", config_.family},
                                         {"world_seeds", seeds},
                                         {"response", response_.source},
                                         {"action", {{"centre", centre}, {"half_width", half}}},
                                         {"dt", config_.body.dt},
                                         {"count_cell", config_.count_cell}})
                             .dump()}};
  if (physics_robots_ > 0) {
    md["physics"] = nlohmann::json({{"share", config_.physics.share},
                                    {"robots", physics_robots_},
                                    {"dr", config_.physics.tier.dr},
                                    {"controller_batch", config_.physics.controller_batch},
                                    {"low_level", config_.physics.tier.policy.string()}})
                        .dump();
  }
  if (config_.student.enabled) {
    md["depth"] = nlohmann::json({{"height", config_.student.depth_height},
                                  {"width", config_.student.depth_width},
                                  {"camera", {{"width", sense_.camera.width},
                                              {"height", sense_.camera.height},
                                              {"hfov_deg", sense_.camera.hfov_deg},
                                              {"vfov_deg", sense_.camera.vfov_deg},
                                              {"clip", sense_.camera.clip}}}})
                      .dump();
  }
  return md;
}

std::unique_ptr<VecEnv> make_navigation(const ConfigReader& env, int num_envs, uint64_t seed) {
  return std::make_unique<NavigationEnv>(NavigationConfig::from_config(env), num_envs, seed);
}

}  // namespace hipan
