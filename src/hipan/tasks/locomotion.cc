#include "hipan/tasks/locomotion.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "hipan/core/error.h"
#include "hipan/core/parallel.h"
#include "hipan/robot/obs_layout.h"
#include "hipan/world/family.h"

namespace hipan {

LocomotionConfig LocomotionConfig::from_config(const ConfigReader& c) {
  LocomotionConfig l;
  l.terrain = TerrainConfig::from_config(c.child("terrain"));
  l.flat = c.child("terrain").get_bool("flat", l.flat);
  l.terrain_seed = static_cast<uint64_t>(c.child("terrain").get_int("seed", 1));
  l.commands = CurriculumConfig::from_config(c.child("commands"));
  l.command_curriculum = c.child("commands").get_bool("curriculum", l.command_curriculum);
  l.standing_share = c.child("commands").get_nonnegative("standing_share", l.standing_share);
  if (l.standing_share > 1.0) c.child("commands").fail("standing_share", "a share in [0, 1]");
  l.rewards = LocoRewardConfig::from_config(c.child("rewards"));
  l.dr_preset = c.get_string("domain_randomization", l.dr_preset);
  l.episode_s = c.get_positive("episode_s", l.episode_s);
  l.resample_s = c.get_positive("resample_s", l.resample_s);
  l.min_period_s = c.get_nonnegative("min_period_s", l.min_period_s);
  l.terrain_curriculum = c.child("terrain").get_bool("curriculum", l.terrain_curriculum);
  const std::string progress = c.child("terrain").get_string("progress", "path");
  if (progress != "path" && progress != "along_command") c.child("terrain").fail("progress", "path or along_command");
  l.terrain_progress = progress == "path" ? LocomotionConfig::Progress::kPath : LocomotionConfig::Progress::kAlongCommand;
  l.max_init_level = static_cast<int>(c.child("terrain").get_int("max_init_level", l.max_init_level));
  l.spawn_jitter = c.get_nonnegative("spawn_jitter", l.spawn_jitter);
  l.action_clip = c.get_positive("action_clip", l.action_clip);
  l.target_margin = c.get_double("target_margin", l.target_margin);
  l.gait = GaitPrior::from_config(c.child("gait"));
  l.command_ranges_from = c.child("commands").get_string("ranges_from", "");
  if (!l.command_ranges_from.empty()) {
    l.command_curriculum = false;
    l.commands.range = policy_command_ranges(PolicyFile::load(l.command_ranges_from));
  }
  l.student_history = static_cast<int>(c.get_int("student_history", l.student_history));
  l.random_initial_age = c.get_bool("random_initial_age", l.random_initial_age);
  const std::string scan = c.get_string("height_scan", "ground");
  if (scan != "ground" && scan != "surface") c.fail("height_scan", "ground or surface");
  l.scan_boxes = scan == "surface";
  // a relative path names a file under the configs folder (sim/reference.yaml)
  if (const std::string f = c.get_string("sim_config", ""); !f.empty()) {
    l.sim_config = std::filesystem::path(f).is_absolute() ? std::filesystem::path(f) : config_dir() / f;
  }
  if (const std::string f = c.get_string("dr_file", ""); !f.empty()) {
    l.dr_file = std::filesystem::path(f).is_absolute() ? std::filesystem::path(f) : config_dir() / f;
  }
  if (l.student_history < 0) c.fail("student_history", "a frame count >= 0 (0: the teacher's layout)");
  return l;
}

ObsLayout locomotion_teacher_layout(const LocalMapsConfig& maps) {
  return ObsLayout::sequential("locomotion_teacher", {{"proprioception", proprioception_layout().size()},
                                                      {"command", kNumCommands},
                                                      {"motion", motion_state_layout().size()},
                                                      {"domain", domain_parameters_layout().size()},
                                                      {"height_scan", maps.scan_size()}});
}

std::array<std::array<double, 2>, kNumCommands> policy_command_ranges(const PolicyFile& policy) {
  std::array<std::array<double, 2>, kNumCommands> r = CurriculumConfig{}.range;
  try {
    const auto j = nlohmann::json::parse(policy.metadata("command_ranges", "{}"));
    const auto& names = command_channel_names();
    for (int k = 0; k < kNumCommands; ++k) {
      if (j.contains(names[k])) r[k] = {j[names[k]][0].get<double>(), j[names[k]][1].get<double>()};
    }
  } catch (const std::exception&) {
    // an unreadable entry: the full ranges
  }
  return r;
}

ObsLayout locomotion_student_layout(int history) {
  return ObsLayout::sequential("locomotion_student",
                               {{"proprioception_history", history * proprioception_layout().size()}, {"command", kNumCommands}});
}

int locomotion_student_history(const ObsLayout& layout) { return student_history(layout); }

SignedPermutation joint_mirror() {
  SignedPermutation p;
  for (int j = 0; j < kNumJoints; ++j) {
    const int leg = j / 3, k = j % 3;
    p.source.push_back(3 * (leg ^ 1) + k);  // FL <-> FR, RL <-> RR (legged_gym order)
    p.sign.push_back(k == 0 ? -1.0f : 1.0f);  // a hip's abduction changes side; thigh and calf do not
  }
  return p;
}

namespace {

// appends `m` shifted by `offset` to `out`
void append(SignedPermutation& out, const SignedPermutation& m, int offset) {
  for (int k = 0; k < m.size(); ++k) out.source.push_back(offset + m.source[k]), out.sign.push_back(m.sign[k]);
}

SignedPermutation signs(const std::vector<float>& s) {
  SignedPermutation p = SignedPermutation::identity(static_cast<int>(s.size()));
  p.sign = s;
  return p;
}

// o_p (57): q, q-dot, the feet in the body frame, contacts, roll and pitch, body angular velocity,
// the previous action
SignedPermutation proprioception_mirror() {
  SignedPermutation p;
  const SignedPermutation joints = joint_mirror();
  const ObsLayout& l = proprioception_layout();
  append(p, joints, l.at("q").offset);
  append(p, joints, l.at("qdot").offset);
  for (int f = 0; f < kNumFeet; ++f) {
    for (int a = 0; a < 3; ++a) {
      p.source.push_back(l.at("feet_body").offset + 3 * (f ^ 1) + a);
      p.sign.push_back(a == 1 ? -1.0f : 1.0f);
    }
  }
  for (int f = 0; f < kNumFeet; ++f) p.source.push_back(l.at("contacts").offset + (f ^ 1)), p.sign.push_back(1.0f);
  append(p, signs({-1, 1}), l.at("roll_pitch").offset);
  append(p, signs({-1, 1, -1}), l.at("angular_velocity_body").offset);
  append(p, joints, l.at("previous_action").offset);
  require(p.size() == l.size(), "locomotion_mirror", "o_p's mirror does not cover its layout");
  return p;
}

}  // namespace

SignedPermutation locomotion_mirror(const ObsLayout& layout, const LocalMapsConfig& maps) {
  SignedPermutation p;
  const int P = proprioception_layout().size();
  for (const ObsSlice& sl : layout.slices) {
    SignedPermutation m;
    if (sl.name == "proprioception") {
      m = proprioception_mirror();
    } else if (sl.name == "proprioception_history") {
      for (int h = 0; h < sl.size / P; ++h) append(m, proprioception_mirror(), h * P);
    } else if (sl.name == "command") {
      m = signs({1, -1, -1, 1, -1});  // vx, vy, wz, h, roll
    } else if (sl.name == "motion") {
      m = signs({1, -1, 1, 1, -1});  // body velocity (x, y, z), height, roll
    } else if (sl.name == "domain") {
      m = signs({1, 1, -1, 1, 1, 1});  // payload, com offset (x, y, z), friction, restitution
      SignedPermutation scales = joint_mirror();
      std::fill(scales.sign.begin(), scales.sign.end(), 1.0f);  // torque scales swap, unsigned
      append(m, scales, domain_parameters_layout().at("torque_scale").offset);
    } else if (sl.name == "height_scan") {
      // the scan's lateral axis is symmetric about the body's x axis: iy -> n - 1 - iy
      const int ny = maps.scan_y.n;
      for (int k = 0; k < sl.size; ++k) m.source.push_back((k / ny) * ny + (ny - 1 - k % ny)), m.sign.push_back(1.0f);
    } else {
      throw Error(fmt::format("locomotion_mirror: layout '{}' has slice '{}', which has no known mirror", layout.name,
                              sl.name));
    }
    require(m.size() == sl.size, "locomotion_mirror", "slice '" + sl.name + "' has the wrong size for its mirror");
    append(p, m, sl.offset);
  }
  return p;
}

Symmetry LocomotionEnv::symmetry() const {
  return {locomotion_mirror(obs_layout(), scan_), locomotion_mirror(critic_layout(), scan_), joint_mirror()};
}

namespace {
constexpr double kOutsideMargin = 0.5;  // m: a robot this close to the world's edge ends its episode
constexpr double kContactForce = 1.0;   // N: a foot pressing this hard touches the ground

ActionMap action_map_of(const LocomotionConfig& c, double dt) {
  ActionMap m;
  m.gait = c.gait;
  m.action_clip = c.action_clip;
  m.target_margin = c.target_margin;
  m.dt = dt;
  return m;
}
}  // namespace

LocomotionEnv::LocomotionEnv(const LocomotionConfig& config, int n, uint64_t seed)
    : config_(config),
      curriculum_(config.commands),
      controller_(1, ActionMap{}) {
  require(n > 0, "locomotion", "num_envs must be positive");
  if (config_.world) {
    terrain_.config = config_.terrain;
    terrain_.config.levels = 1;
    terrain_.config.types = {TerrainType::kFlat};
    terrain_.config.border = 0.0;
    terrain_.config.tile_size = std::min(config_.world->size.x(), config_.world->size.y());
    terrain_.world = *config_.world;
    config_.terrain_curriculum = false;
  } else if (config_.flat) {
    terrain_.config = config_.terrain;
    terrain_.config.levels = 1;
    terrain_.config.types = {TerrainType::kFlat};
    terrain_.config.tile_size = 24.0;
    terrain_.world = make_flat_world({terrain_.config.tile_size + 2 * terrain_.config.border,
                                      terrain_.config.tile_size + 2 * terrain_.config.border});
  } else {
    terrain_ = make_terrain(config_.terrain, config_.terrain_seed);
  }
  const SimConfig sim_config =
      SimConfig::load(config_.sim_config.empty() ? config_dir() / "sim" / "sim.yaml" : config_.sim_config);
  DomainRandomization dr =
      DomainRandomization::load(config_.dr_file.empty() ? config_dir() / "sim" / "domain_randomization.yaml"
                                                        : config_.dr_file,
                                config_.dr_preset);
  if (!config_.pushes) dr.push_interval = 0.0;
  model_ = SimModel::build(&terrain_.world, sim_config.solver);
  sim_ = std::make_unique<SimBatch>(*model_, n, seed, sim_config, dr);
  if (config_.scan_boxes || terrain_.world.boxes.empty()) {
    maps_ = WorldMaps::build(terrain_.world, MapsConfig{terrain_.world.ground.resolution, 2.0});
  } else {
    World ground = terrain_.world;
    ground.boxes.clear();
    maps_ = WorldMaps::build(ground, MapsConfig{terrain_.world.ground.resolution, 2.0});
  }
  layout_ = locomotion_teacher_layout(scan_);
  if (config_.student_history > 0) student_layout_ = locomotion_student_layout(config_.student_history);
  config_.rewards.dt = sim_config.decimation * sim_config.solver.timestep;
  const double dt = config_.rewards.dt;
  controller_ = LowLevelController(n, action_map_of(config_, dt), nullptr, nullptr, config_.student_history);
  episode_steps_ = static_cast<int>(std::lround(config_.episode_s / dt));
  resample_steps_ = std::max(1, static_cast<int>(std::lround(config_.resample_s / dt)));
  min_period_steps_ = static_cast<int>(std::lround(config_.min_period_s / dt));
  robots_.resize(n);
  for (int i = 0; i < n; ++i) {
    Robot& r = robots_[i];
    r.rng = Rng(seed, 0x10c0 + static_cast<uint64_t>(i));
    r.column = i % terrain_.columns();
    r.level = static_cast<int>(r.rng.uniform_int(0, std::min(config_.max_init_level, terrain_.config.levels - 1)));
  }
  offsets_.assign(static_cast<size_t>(n) * kNumJoints, 0.0f);
  frame_.assign(static_cast<size_t>(n) * proprioception_layout().size(), 0.0f);
  terms_.resize(n);
  collided_.assign(n, 0), restarted_.assign(n, 0);
  fall_causes_.assign(n, FallCause::kNone);
  for (const char* name : locomotion_term_names()) term_keys_.push_back(std::string("reward/") + name);
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  reset(all);
  age_randomly();
}

double progress_along_command(Vec2 delta, double yaw, double vx, double vy) {
  const double speed = std::hypot(vx, vy);
  if (speed < 1e-9) return 0.0;
  const double c = std::cos(yaw), s = std::sin(yaw);
  const Vec2 dir{(c * vx - s * vy) / speed, (s * vx + c * vy) / speed};
  return delta.dot(dir);
}

void LocomotionEnv::age_randomly() {
  if (!config_.random_initial_age) return;  // no draw: older configs keep their random streams
  for (Robot& r : robots_) r.steps = static_cast<int>(r.rng.uniform_int(0, episode_steps_ - 1));
}

LocomotionEnv::~LocomotionEnv() = default;

void LocomotionEnv::place(int id, int level, int column) {
  Robot& r = robots_[id];
  r.level = std::clamp(level, 0, terrain_.config.levels - 1);
  r.column = std::clamp(column, 0, terrain_.columns() - 1);
  reset({id});
}

void LocomotionEnv::set_spawn_pose(int id, Vec2 xy, double yaw) {
  robots_[id].fixed_spawn = std::pair{xy, yaw};
  reset({id});
}

void LocomotionEnv::reset(const std::vector<int>& ids) {
  for (int id : ids) {
    Robot& r = robots_[id];
    double yaw = 0;
    if (r.fixed_spawn) {
      r.spawn = r.fixed_spawn->first, yaw = r.fixed_spawn->second;
    } else {
      const Vec2 c = terrain_.tile_center(r.level, r.column);
      const double j = config_.spawn_jitter;
      r.spawn = {c.x() + r.rng.uniform(-j, j), c.y() + r.rng.uniform(-j, j)};
      yaw = r.rng.uniform(-kPi, kPi);
    }
    const double ground = terrain_.world.ground_height(r.spawn.x(), r.spawn.y());
    sim_->set_spawn(id, Vec3(r.spawn.x(), r.spawn.y(), ground + RobotSpec::go1().nominal_height + 0.04), yaw);
    sim_->reset({id});
    r.steps = 0;
    r.speed_sum = 0;
    r.travelled = 0;
    r.last_xy = r.spawn;
    r.a1.fill(0);
    r.a2.fill(0);
    r.qd_prev.fill(0);
    r.air_time.fill(0);
    r.last_contact.fill(1);
    // the controller's episode: the stride's phase, the student's history filled with o_p now
    const double phase = config_.gait.enabled ? r.rng.uniform(0.0, 2 * kPi) : controller_.phase(id);
    float* frame = frame_.data() + static_cast<size_t>(id) * proprioception_layout().size();
    if (config_.student_history > 0) sim_->proprioception(id, frame);
    controller_.reset(id, phase, frame);
    new_command(id);
  }
}

void LocomotionEnv::new_command(int id) {
  Robot& r = robots_[id];
  r.period_steps = 0;
  r.err_sum.fill(0);
  if (!r.held) {
    if (config_.command_curriculum) {
      r.cell = curriculum_.sample(r.rng, r.cmd);
    } else {
      for (int k = 0; k < kNumCommands; ++k) r.cmd[k] = r.rng.uniform(config_.commands.range[k][0], config_.commands.range[k][1]);
      r.cell = curriculum_.cell_of(r.cmd);
    }
    // no draw at share 0: older configs keep their random streams
    if (config_.standing_share > 0.0 && r.rng.uniform(0.0, 1.0) < config_.standing_share) {
      r.cmd[kCmdVx] = r.cmd[kCmdVy] = r.cmd[kCmdWz] = 0.0;
      r.cell = curriculum_.cell_of(r.cmd);  // scored where it is: the standing cell of its posture
    }
  }
  sim_->set_posture_command(id, r.cmd[kCmdHeight], r.cmd[kCmdRoll]);
}

void LocomotionEnv::hold_command(int id, const std::optional<std::array<double, kNumCommands>>& command) {
  Robot& r = robots_[id];
  r.held = command.has_value();
  if (command) r.cmd = *command;
  r.cell = curriculum_.cell_of(r.cmd);
  r.period_steps = 0;
  r.err_sum.fill(0);
  sim_->set_posture_command(id, r.cmd[kCmdHeight], r.cmd[kCmdRoll]);
}

std::array<double, kNumCommands> LocomotionEnv::achieved(int id) const {
  float m[5];
  sim_->motion_state(id, m);
  const mjData* d = sim_->data(id);
  const double wz = d->qvel[model_->index().root_dof + 5];
  return {m[0], m[1], wz, m[3], m[4]};
}

void LocomotionEnv::close_period(int id, bool failed) {
  Robot& r = robots_[id];
  if (config_.command_curriculum && !r.held && (failed || r.period_steps >= min_period_steps_)) {
    std::array<double, kNumCommands> e{};
    // the period's mean tracking error: |mean achieved - command|. a trot's velocities, height and roll
    // oscillate within each stride; the mean of |error| counted that as mistracking and no period of
    // the first gait-prior run passed in 2 M samples (docs/history/training-log.md, "v6")
    for (int k = 0; k < kNumCommands; ++k) e[k] = failed ? 1e9 : std::abs(r.err_sum[k]) / std::max(1, r.period_steps);
    scored_cells_.push_back(r.cell);
    scored_errors_.push_back(e);
  }
  r.period_steps = 0;
  r.err_sum.fill(0);
}

void LocomotionEnv::end_episode(int id, bool fell) {
  Robot& r = robots_[id];
  close_period(id, fell);
  ++episodes_;
  falls_ += fell;
  if (config_.terrain_curriculum && !config_.flat) {
    // legged_gym's rule, made fit for commands that start slow: up when the robot walked out of
    // its tile, or walked most of what it was commanded (at least a metre) without falling;
    // down when it fell or walked less than half of it
    const Vec3 p = sim_->base_position(id);
    const double dist = std::hypot(p.x() - r.spawn.x(), p.y() - r.spawn.y());
    const double commanded = r.speed_sum * config_.rewards.dt;
    const bool up = !fell && (dist > terrain_.config.tile_size / 2 || (commanded > 1.0 && r.travelled > 0.8 * commanded));
    const bool down = !up && (fell || r.travelled < 0.5 * commanded);
    if (up) {
      ++r.level;
      if (r.level >= terrain_.config.levels) {
        r.level = static_cast<int>(r.rng.uniform_int(0, terrain_.config.levels - 1));
      }
    } else if (down) {
      r.level = std::max(0, r.level - 1);
    }
  }
  reset({id});
}

void LocomotionEnv::write_obs(int id, float* out) const {
  const Robot& r = robots_[id];
  int k = 0;
  sim_->proprioception(id, out + k);
  k += proprioception_layout().size();
  for (int c = 0; c < kNumCommands; ++c) out[k++] = static_cast<float>(r.cmd[c]);
  sim_->motion_state(id, out + k);
  k += motion_state_layout().size();
  sim_->domain_parameters(id, out + k);
  k += domain_parameters_layout().size();
  const Vec3 p = sim_->base_position(id);
  const Vec3 e = sim_->euler(id);
  height_scan(maps_, scan_, PlanarPose{p.x(), p.y(), e.z()}, p.z(), out + k);
}

void LocomotionEnv::observe(float* obs, float* critic) const {
  const int d = layout_.size();
  if (config_.student_history > 0) {
    const int ds = student_layout_.size();
    parallel_for(num_envs(), [&](int64_t i) {
      controller_.student_obs(static_cast<int>(i), robots_[i].cmd, obs + i * ds);
      if (critic != nullptr && critic != obs) write_obs(static_cast<int>(i), critic + i * d);
    });
    return;
  }
  parallel_for(num_envs(), [&](int64_t i) { write_obs(static_cast<int>(i), obs + i * d); });
  if (critic != nullptr && critic != obs) std::memcpy(critic, obs, sizeof(float) * d * num_envs());
}

void LocomotionEnv::step(const float* actions, StepResult& out) {
  const int n = num_envs(), d = layout_.size();
  // the controller maps the network's actions to the pd offsets: clip, the gait prior, the joint range
  parallel_for(n, [&](int64_t i) {
    controller_.map_action(static_cast<int>(i), robots_[i].cmd, actions + i * kNumJoints,
                           offsets_.data() + i * kNumJoints);
  });
  sim_->step(offsets_);
  out.rewards.assign(n, 0);
  out.terminated.assign(n, 0);
  out.truncated.assign(n, 0);
  out.final_critic_obs.assign(static_cast<size_t>(n) * d, 0);
  const double penalty = penalty_scale(config_.rewards, step_count_);
  ++step_count_;
  parallel_for(n, [&](int64_t i64) {
    const int i = static_cast<int>(i64);
    const LocoStep s = step_state(i, offsets_.data() + i64 * kNumJoints);
    const LocoReward rw = locomotion_reward(s, config_.rewards, penalty);
    out.rewards[i] = static_cast<float>(rw.total);
    terms_[i] = rw.terms;
    collided_[i] = s.collision;
  });
  end_of_step(out);
  log_step(out, penalty);
}

LocoStep LocomotionEnv::step_state(int i, const float* offsets) {
  Robot& r = robots_[i];
  const mjData* md = sim_->data(i);
  const RobotIndex& ix = model_->index();
  // r5 and r6 read a = dq (SPEC §4: the pd targets are q0 + dq), i.e. the offsets times the action
  // scale; on the raw output they were 16x too strong (docs/history/training-log.md, v3)
  const double scale = RobotSpec::go1().action_scale;
  LocoStep s;
  s.cmd = r.cmd;
  float m[5];
  sim_->motion_state(i, m);  // one ground ray per step
  const std::array<double, kNumCommands> a{m[0], m[1], md->qvel[ix.root_dof + 5], m[3], m[4]};
  for (int k = 0; k < 3; ++k) s.v_body[k] = m[k], s.w_body[k] = md->qvel[ix.root_dof + 3 + k];
  s.height = a[kCmdHeight];
  const Vec3 e = sim_->euler(i);
  s.roll = e.x(), s.pitch = e.y();
  for (int j = 0; j < kNumJoints; ++j) {
    s.action[j] = scale * offsets[j];
    s.qd[j] = md->qvel[ix.dof[j]];
  }
  s.action_prev = r.a1, s.action_prev2 = r.a2, s.qd_prev = r.qd_prev;
  s.torque = sim_->torques(i);
  s.joint_limit = sim_->joint_limit(i);
  if (s.joint_limit && config_.rewards.joint_limit_tolerance > 0) {
    // beyond the range by more than the tolerance (r11, issue #45)
    const RobotSpec& spec = RobotSpec::go1();
    const double tol = config_.rewards.joint_limit_tolerance;
    s.joint_limit = false;
    for (int j = 0; j < kNumJoints; ++j) {
      const double q = md->qpos[ix.qpos[j]];
      if (q < spec.q_min[j] - tol || q > spec.q_max[j] + tol) s.joint_limit = true;
    }
  }
  s.collision = sim_->collided(i);
  // legged_gym's air time: a contact counts if seen now or last step (mujoco's contacts flicker)
  const auto forces = sim_->foot_forces(i);
  for (int f = 0; f < kNumFeet; ++f) {
    const bool contact = forces[f] > kContactForce;
    const bool filtered = contact || r.last_contact[f];
    r.last_contact[f] = contact;
    r.air_time[f] += config_.rewards.dt;
    s.touchdown[f] = filtered && r.air_time[f] > config_.rewards.dt + 1e-9;
    s.air_time[f] = r.air_time[f];
    if (filtered) r.air_time[f] = 0;
  }
  // the robot's step memory: actions, joint velocities, the period's tracking bias, the path
  r.a2 = r.a1, r.a1 = s.action, r.qd_prev = s.qd;
  for (int k = 0; k < kNumCommands; ++k) r.err_sum[k] += a[k] - r.cmd[k];  // signed: the period's bias
  ++r.period_steps;
  ++r.steps;
  r.speed_sum += std::hypot(r.cmd[kCmdVx], r.cmd[kCmdVy]);
  const Vec3 pos = sim_->base_position(i);
  const Vec2 delta{pos.x() - r.last_xy.x(), pos.y() - r.last_xy.y()};
  r.travelled += config_.terrain_progress == LocomotionConfig::Progress::kPath
                     ? delta.norm()
                     : progress_along_command(delta, sim_->euler(i).z(), r.cmd[kCmdVx], r.cmd[kCmdVy]);
  r.last_xy = {pos.x(), pos.y()};
  return s;
}

void LocomotionEnv::end_of_step(StepResult& out) {
  const int n = num_envs(), d = layout_.size();
  scored_cells_.clear();
  scored_errors_.clear();
  std::fill(restarted_.begin(), restarted_.end(), 0);
  std::fill(fall_causes_.begin(), fall_causes_.end(), FallCause::kNone);
  for (int i = 0; i < n; ++i) {
    Robot& r = robots_[i];
    const Vec3 p = sim_->base_position(i);
    const double margin = kOutsideMargin;
    const bool outside = p.x() < margin || p.y() < margin || p.x() > terrain_.world.size.x() - margin ||
                         p.y() > terrain_.world.size.y() - margin;
    if (sim_->fell(i)) {
      out.terminated[i] = 1;
      fall_causes_[i] = sim_->fall_cause(i);
      end_episode(i, true);
      restarted_[i] = 1;
    } else if (r.steps >= episode_steps_ || outside) {
      out.truncated[i] = 1;
      write_obs(i, out.final_critic_obs.data() + static_cast<size_t>(i) * d);
      end_episode(i, false);
      restarted_[i] = 1;
    } else if (r.period_steps >= resample_steps_) {
      close_period(i, false);
      new_command(i);
    }
  }
  if (config_.command_curriculum) curriculum_.update(scored_cells_, scored_errors_);
  // the student's history: o_p after the step (restarted robots were filled at their reset)
  if (config_.student_history > 0) {
    const int P = proprioception_layout().size();
    parallel_for(n, [&](int64_t i) {
      if (restarted_[i]) return;
      float* frame = frame_.data() + i * P;
      sim_->proprioception(static_cast<int>(i), frame);
      controller_.record(static_cast<int>(i), frame);
    });
  }
}

void LocomotionEnv::log_step(StepResult& out, double penalty) {
  const int n = num_envs();
  for (int k = 0; k < kNumLocoTerms; ++k) {
    double sum = 0;
    for (int i = 0; i < n; ++i) sum += terms_[i][k];
    out.extras[term_keys_[k]] = sum / n;
  }
  double level = 0, coll = 0, fell = 0;
  for (int i = 0; i < n; ++i) level += robots_[i].level, coll += collided_[i], fell += fall_causes_[i] != FallCause::kNone;
  out.extras["terrain_level"] = level / n;
  out.extras["collision_rate"] = coll / n;
  out.extras["fall_rate"] = fell / n;
  if (config_.command_curriculum) {
    // without the curriculum (the student's uniform commands) these would describe an unused grid
    out.extras["curriculum"] = curriculum_.open_share();
    out.extras["posture_mastery"] = curriculum_.posture_mastery();
    // the share of scored command periods that tracked every channel, a moving average over ~50
    // periods (the trainer logs an iteration's last step, which alone scores a period or none)
    for (const auto& e : scored_errors_) {
      const double pass = curriculum_.tracked(e) ? 1.0 : 0.0;
      pass_rate_ = pass_rate_ < 0 ? pass : pass_rate_ + 0.02 * (pass - pass_rate_);
    }
    out.extras["curriculum/pass_rate"] = std::max(0.0, pass_rate_);
    const auto rr = curriculum_.reached_ranges();
    out.extras["range/vx_max"] = rr[kCmdVx][1];
    out.extras["range/wz_max"] = rr[kCmdWz][1];
    out.extras["range/h_min"] = rr[kCmdHeight][0];
    out.extras["range/roll_max"] = rr[kCmdRoll][1];
  }
  out.extras["penalty_scale"] = penalty;
  out.extras["instabilities"] = static_cast<double>(sim_->instabilities());
}

std::string LocomotionEnv::save_state() const {
  nlohmann::json j;
  const std::string w = curriculum_.save_state();
  j["curriculum"] = std::vector<uint8_t>(w.begin(), w.end());
  nlohmann::json robots = nlohmann::json::array();
  for (const Robot& r : robots_) {
    robots.push_back({{"rng", r.rng.state()}, {"level", r.level}, {"column", r.column}});
  }
  j["robots"] = robots;
  j["columns"] = terrain_.columns();
  j["episodes"] = episodes_;
  j["falls"] = falls_;
  j["steps"] = step_count_;
  return j.dump();
}

void LocomotionEnv::load_state(const std::string& state) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(state);
    const std::vector<uint8_t> w = j.at("curriculum").get<std::vector<uint8_t>>();
    curriculum_.load_state(std::string(w.begin(), w.end()));
    const auto& robots = j.at("robots");
    if (robots.size() != robots_.size()) {
      throw Error(fmt::format("locomotion: the saved state has {} robots, this env {}", robots.size(), robots_.size()));
    }
    // a run resumed on a terrain with other columns (issue #45: v8k's five, then the obstacles'
    // sixth) deals the robots over the new columns as a fresh run does, each keeping its level
    const int columns = j.value("columns", 5);
    for (size_t i = 0; i < robots_.size(); ++i) {
      robots_[i].rng.set_state(robots[i].at("rng").get<std::array<uint64_t, 4>>());
      robots_[i].level = std::clamp(robots[i].at("level").get<int>(), 0, terrain_.config.levels - 1);
      robots_[i].column = columns == terrain_.columns() ? robots[i].at("column").get<int>()
                                                        : static_cast<int>(i) % terrain_.columns();
    }
    episodes_ = j.at("episodes").get<int64_t>();
    falls_ = j.at("falls").get<int64_t>();
    step_count_ = j.at("steps").get<int64_t>();
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("locomotion: unreadable saved env state (") + e.what() + ")");
  }
  // episodes in flight restart from their spawns (mujoco's state is not checkpointed)
  std::vector<int> all(robots_.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  reset(all);
  age_randomly();
}

std::map<std::string, std::string> LocomotionEnv::metadata() const {
  nlohmann::json ranges;
  const auto rr = curriculum_.reached_ranges();
  const auto& names = command_channel_names();
  for (int k = 0; k < kNumCommands; ++k) ranges[names[k]] = {rr[k][0], rr[k][1]};
  return {{"command_ranges", ranges.dump()}, {"gait", config_.gait.to_json()}};
}

std::unique_ptr<VecEnv> make_locomotion(const ConfigReader& env, int num_envs, uint64_t seed) {
  return std::make_unique<LocomotionEnv>(LocomotionConfig::from_config(env), num_envs, seed);
}

}  // namespace hipan
