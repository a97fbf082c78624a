#include "hipan/sim/sim_batch.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "hipan/core/error.h"
#include "hipan/core/parallel.h"
#include "hipan/robot/kinematics.h"

namespace hipan {

DomainRandomization DomainRandomization::load(const std::filesystem::path& file, const std::string& name) {
  const ConfigReader root = ConfigReader::load(file);
  if (!root.has(name)) {
    throw UsageError(fmt::format("unknown domain-randomisation preset '{}' (known: {})", name,
                                 fmt::join(root.keys(), ", ")));
  }
  const ConfigReader c = root.child(name);
  DomainRandomization d;
  d.name = name;
  d.payload = c.get_range("payload", d.payload);
  d.com_offset = c.get_range("com_offset", d.com_offset);
  d.friction = c.get_range("friction", d.friction);
  d.restitution = c.get_range("restitution", d.restitution);
  d.torque_scale = c.get_range("torque_scale", d.torque_scale);
  d.push_interval = c.get_double("push_interval", d.push_interval);
  d.push_velocity = c.get_nonnegative("push_velocity", d.push_velocity);
  d.shove_interval = c.get_double("shove_interval", d.shove_interval);
  d.shove_velocity = c.get_nonnegative("shove_velocity", d.shove_velocity);
  d.shove_yaw_rate = c.get_nonnegative("shove_yaw_rate", d.shove_yaw_rate);
  if (d.friction[0] <= 0 || d.torque_scale[0] <= 0 || d.restitution[0] < 0 || d.restitution[1] >= 1) {
    c.fail("friction", "positive friction and torque scales, restitution in [0, 1)");
  }
  c.check_unknown();  // the chosen preset's fields (the other presets are not read)
  return d;
}

SimConfig SimConfig::from_config(const ConfigReader& c) {
  SimConfig s;
  s.solver = SolverConfig::from_config(c.child("solver"));
  s.decimation = static_cast<int>(c.get_int("decimation", s.decimation));
  if (s.decimation < 1) c.fail("decimation", "a positive integer");
  s.max_joint_velocity = c.get_positive("max_joint_velocity", s.max_joint_velocity);
  const ConfigReader f = c.child("falls");
  s.falls.min_height = f.get_double("min_height", s.falls.min_height);
  s.falls.roll_margin = f.get_positive("roll_margin", s.falls.roll_margin);
  s.falls.max_pitch = f.get_positive("max_pitch", s.falls.max_pitch);
  s.falls.trunk_contact = f.get_bool("trunk_contact", s.falls.trunk_contact);
  s.falls.trunk_obstacle_contact = f.get_bool("trunk_obstacle_contact", s.falls.trunk_obstacle_contact);
  return s;
}

SimConfig SimConfig::load(const std::filesystem::path& file) {
  const ConfigReader c = ConfigReader::load(file);
  SimConfig s = from_config(c);
  c.check_unknown();
  return s;
}

namespace {

// the contact damping ratio whose bounce has this restitution (a linear spring-damper)
double damping_ratio_for(double restitution) {
  if (restitution <= 1e-9) return 1.0;
  const double l = std::log(restitution);
  return -l / std::sqrt(kPi * kPi + l * l);
}

Vec3 quat_to_euler(const mjtNum* q) { return euler_xyz_of_quaternion(q[0], q[1], q[2], q[3]); }

void euler_to_quat(double roll, double pitch, double yaw, mjtNum* q) {
  const double cr = std::cos(roll / 2), sr = std::sin(roll / 2), cp = std::cos(pitch / 2),
               sp = std::sin(pitch / 2), cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
  q[0] = cr * cp * cy + sr * sp * sy;
  q[1] = sr * cp * cy - cr * sp * sy;
  q[2] = cr * sp * cy + sr * cp * sy;
  q[3] = cr * cp * sy - sr * sp * cy;
}

}  // namespace

SimBatch::SimBatch(const SimModel& model, int n, uint64_t seed, const SimConfig& config,
                   const DomainRandomization& dr)
    : model_(model), config_(config), dr_(dr) {
  require(n > 0, "SimBatch", "the number of robots must be positive");
  robots_.resize(n);
  unstable_.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    models_.push_back(mj_copyModel(nullptr, model.model()));
    data_.push_back(mj_makeData(models_.back()));
    robots_[i].rng = Rng(seed, static_cast<uint64_t>(i));
  }
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  reset(all);
}

SimBatch::~SimBatch() {
  for (mjData* d : data_) mj_deleteData(d);
  for (mjModel* m : models_) mj_deleteModel(m);
}

void SimBatch::set_spawn(int id, const Vec3& position, double yaw) {
  robots_[id].spawn = position;
  robots_[id].spawn_yaw = yaw;
}

void SimBatch::add_base_velocity(int id, const Vec3& linear, const Vec3& angular) {
  require(id >= 0 && id < size(), "SimBatch::add_base_velocity", "robot id out of range");
  mjtNum* v = data_[id]->qvel + model_.index().root_dof;
  for (int a = 0; a < 3; ++a) v[a] += linear[a], v[3 + a] += angular[a];
}

void SimBatch::set_posture_command(int id, double height, double roll) {
  robots_[id].command_height = height;
  robots_[id].command_roll = roll;
}

void SimBatch::reset(const std::vector<int>& ids) {
  for (int id : ids) {
    require(id >= 0 && id < size(), "SimBatch::reset", "robot id out of range");
    reset_one(id);
  }
}

void SimBatch::reset_one(int id) {
  Robot& r = robots_[id];
  mjModel* m = models_[id];
  const mjModel* base = model_.model();
  const RobotIndex& ix = model_.index();
  // draw this episode's parameters and write them into the robot's model copy
  DrawnParameters& p = r.params;
  p.payload = r.rng.uniform(dr_.payload[0], dr_.payload[1]);
  for (int k = 0; k < 3; ++k) p.com_offset[k] = r.rng.uniform(dr_.com_offset[0], dr_.com_offset[1]);
  p.friction = r.rng.uniform(dr_.friction[0], dr_.friction[1]);
  p.restitution = r.rng.uniform(dr_.restitution[0], dr_.restitution[1]);
  for (auto& s : p.torque_scale) s = r.rng.uniform(dr_.torque_scale[0], dr_.torque_scale[1]);
  const int tb = ix.trunk_body;
  m->body_mass[tb] = base->body_mass[tb] + p.payload;
  r.mass = 0;
  for (int b = 0; b < m->nbody; ++b) {
    if (m->body_rootid[b] == tb) r.mass += m->body_mass[b];
  }
  for (int k = 0; k < 3; ++k) m->body_ipos[3 * tb + k] = base->body_ipos[3 * tb + k] + p.com_offset[k];
  const double zeta = damping_ratio_for(p.restitution);
  for (int g : ix.robot_geoms) {
    m->geom_friction[3 * g] = p.friction;
    m->geom_solref[2 * g + 1] = zeta;
  }
  // the state: standing at q0 at the spawn
  mjData* d = data_[id];
  mj_resetData(m, d);
  RobotState s;
  s.position = r.spawn;
  s.yaw = r.spawn_yaw;
  s.q = RobotSpec::go1().q0;
  set_state(id, s);
  r.last_action.fill(0);
  r.target = RobotSpec::go1().q0;
  r.time_since_push = 0;
  r.time_since_shove = 0;
  r.command_height = RobotSpec::go1().nominal_height;
  r.command_roll = 0;
}

void SimBatch::set_state(int id, const RobotState& s) {
  const mjModel* m = models_[id];
  mjData* d = data_[id];
  const RobotIndex& ix = model_.index();
  mju_zero(d->qvel, m->nv);
  mju_zero(d->qacc_warmstart, m->nv);
  for (int k = 0; k < 3; ++k) d->qpos[ix.root_qpos + k] = s.position[k];
  euler_to_quat(s.roll, s.pitch, s.yaw, d->qpos + ix.root_qpos + 3);
  for (int k = 0; k < 3; ++k) d->qvel[ix.root_dof + k] = s.linear_velocity[k];
  for (int j = 0; j < kNumJoints; ++j) d->qpos[ix.qpos[j]] = s.q[j];
  robots_[id].target = s.q;
  mj_forward(m, d);
  update_flags(id);
}

bool SimBatch::unstable(int id) const {
  const mjModel* m = models_[id];
  const mjData* d = data_[id];
  for (int i = 0; i < m->nq; ++i) {
    if (!std::isfinite(d->qpos[i])) return true;
  }
  for (int i = 0; i < m->nv; ++i) {
    if (!std::isfinite(d->qvel[i]) || std::abs(d->qvel[i]) > config_.max_joint_velocity) return true;
  }
  return d->warning[mjWARN_BADQACC].number > 0 || d->warning[mjWARN_BADQPOS].number > 0 ||
         d->warning[mjWARN_BADQVEL].number > 0;
}

void SimBatch::physics_step(int id, double kp, double kd) {
  Robot& r = robots_[id];
  const mjModel* m = models_[id];
  mjData* d = data_[id];
  const RobotIndex& ix = model_.index();
  const RobotSpec& spec = RobotSpec::go1();
  // pd at the physics rate, scaled per motor, then clipped to the torque limits
  for (int j = 0; j < kNumJoints; ++j) {
    const double pd = kp * (r.target[j] - d->qpos[ix.qpos[j]]) - kd * d->qvel[ix.dof[j]];
    r.torque[j] = std::clamp(r.params.torque_scale[j] * pd, -spec.torque_limit[j], spec.torque_limit[j]);
    d->ctrl[ix.actuator[j]] = r.torque[j];
  }
  mj_step(m, d);
  // the obstacles' push on the robot over this substep (issue #45: what a collision shoves): each
  // robot-box contact's force, from its contact frame to the world's, on the robot's side
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    const bool r1 = ix.is_robot_geom[con.geom1], r2 = ix.is_robot_geom[con.geom2];
    if (r1 == r2 || ix.is_ground_geom[r1 ? con.geom2 : con.geom1]) continue;
    mjtNum f[6];
    mj_contactForce(m, d, c, f);
    // the force acts on geom2 along the frame's rows (the first is the normal, from geom1 to geom2)
    const double sign = r2 ? 1.0 : -1.0;
    for (int a = 0; a < 2; ++a) {
      r.obstacle_impulse[a] += sign * m->opt.timestep *
                               (con.frame[a] * f[0] + con.frame[3 + a] * f[1] + con.frame[6 + a] * f[2]);
    }
  }
}

void SimBatch::step(const std::vector<float>& actions) {
  const size_t n = robots_.size();
  if (actions.size() != n * kNumJoints) {
    throw Error(fmt::format("SimBatch::step: expected {} x {} actions, got {} values", n, kNumJoints, actions.size()));
  }
  for (size_t i = 0; i < actions.size(); ++i) {
    if (!std::isfinite(actions[i])) {
      throw Error(fmt::format("SimBatch::step: action {} of robot {} is not a finite number", i % kNumJoints,
                              i / kNumJoints));
    }
  }
  const double policy_dt = config_.decimation * config_.solver.timestep;
  std::vector<uint8_t>& reset_me = unstable_;
  std::fill(reset_me.begin(), reset_me.end(), 0);
  parallel_for(static_cast<int64_t>(n), [&](int64_t id) {
    Robot& r = robots_[id];
    const RobotSpec& spec = RobotSpec::go1();
    for (int j = 0; j < kNumJoints; ++j) {
      r.last_action[j] = actions[id * kNumJoints + j];
      r.target[j] = spec.q0[j] + spec.action_scale * r.last_action[j];
    }
    // a push: a planar velocity change of the trunk (an impulse), every push_interval seconds
    r.time_since_push += policy_dt;
    if (dr_.push_interval > 0 && r.time_since_push >= dr_.push_interval) {
      r.time_since_push = 0;
      mjData* d = data_[id];
      const int rd = model_.index().root_dof;
      d->qvel[rd] += r.rng.uniform(-dr_.push_velocity, dr_.push_velocity);
      d->qvel[rd + 1] += r.rng.uniform(-dr_.push_velocity, dr_.push_velocity);
    }
    // a shove: sideways in the body's frame, with a twist (no draw while off: older streams kept)
    r.time_since_shove += policy_dt;
    if (dr_.shove_interval > 0 && r.time_since_shove >= dr_.shove_interval) {
      r.time_since_shove = 0;
      mjData* d = data_[id];
      const int rd = model_.index().root_dof;
      const double yaw = euler(static_cast<int>(id)).z();
      const double side = r.rng.bernoulli(0.5) ? 1.0 : -1.0;
      const double v = side * r.rng.uniform(0.5 * dr_.shove_velocity, dr_.shove_velocity);
      d->qvel[rd] += -std::sin(yaw) * v;
      d->qvel[rd + 1] += std::cos(yaw) * v;
      d->qvel[rd + 5] += r.rng.uniform(-dr_.shove_yaw_rate, dr_.shove_yaw_rate);
    }
    r.obstacle_impulse = Vec2::Zero();
    for (int k = 0; k < config_.decimation; ++k) physics_step(static_cast<int>(id), spec.kp, spec.kd);
    if (unstable(static_cast<int>(id))) {
      reset_me[id] = 1;
      return;
    }
    update_flags(static_cast<int>(id));
  });
  // numerical trouble resets that robot only, and is counted
  for (size_t id = 0; id < n; ++id) {
    if (!reset_me[id]) continue;
    ++instabilities_;
    reset_one(static_cast<int>(id));
    robots_[id].fall_cause = FallCause::kUnstable;
  }
}

bool SimBatch::step_pd(int id, const std::array<double, kNumJoints>& targets, double kp, double kd) {
  for (double t : targets) {
    if (!std::isfinite(t)) throw Error(fmt::format("SimBatch::step_pd: robot {}'s target is not a finite number", id));
  }
  if (!std::isfinite(kp) || !std::isfinite(kd) || kp < 0 || kd < 0) {
    throw Error(fmt::format("SimBatch::step_pd: gains kp {} and kd {} must be finite and non-negative", kp, kd));
  }
  robots_[id].target = targets;
  robots_[id].obstacle_impulse = Vec2::Zero();
  physics_step(id, kp, kd);
  if (unstable(id)) {
    ++instabilities_;
    reset_one(id);
    robots_[id].fall_cause = FallCause::kUnstable;
    return false;
  }
  update_flags(id);
  return true;
}

void SimBatch::update_flags(int id) {
  Robot& r = robots_[id];
  const mjModel* m = models_[id];
  const mjData* d = data_[id];
  const RobotIndex& ix = model_.index();
  r.height = measure_base_height(id);
  r.foot_force = measure_foot_forces(id);
  r.collision = false;
  r.obstacle_collision = false;
  bool trunk_contact = false;
  const FallLimits& f = config_.falls;
  for (int c = 0; c < d->ncon; ++c) {
    const int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
    const bool r1 = ix.is_robot_geom[g1], r2 = ix.is_robot_geom[g2];
    if (r1 == r2) continue;  // robot-world contacts only
    const int robot_geom = r1 ? g1 : g2;
    const bool ground = ix.is_ground_geom[r1 ? g2 : g1];
    if (!ix.is_foot_geom[robot_geom]) {
      r.collision = true;
      if (!ground) r.obstacle_collision = true;
    }
    if (m->geom_bodyid[robot_geom] == ix.trunk_body && (ground || f.trunk_obstacle_contact)) trunk_contact = true;
  }
  r.joint_limit = false;
  const RobotSpec& spec = RobotSpec::go1();
  for (int j = 0; j < kNumJoints; ++j) {
    const double q = d->qpos[ix.qpos[j]];
    if (q < spec.q_min[j] || q > spec.q_max[j]) r.joint_limit = true;
  }
  const Vec3 e = euler(id);
  // roll: a fall beyond the band from upright to the commanded roll, widened by the margin, so a body
  // still rolling towards a new command is not one (a step from 0 to 1 rad was a "fall" at once)
  const double roll_lo = std::min(0.0, r.command_roll) - f.roll_margin;
  const double roll_hi = std::max(0.0, r.command_roll) + f.roll_margin;
  r.fall_cause = base_height(id) < f.min_height          ? FallCause::kLow
                 : e.x() < roll_lo || e.x() > roll_hi     ? FallCause::kRoll
                 : std::abs(e.y()) > f.max_pitch          ? FallCause::kPitch
                 : f.trunk_contact && trunk_contact       ? FallCause::kTrunkContact
                                                          : FallCause::kNone;
}

const char* fall_cause_name(FallCause cause) {
  switch (cause) {
    case FallCause::kNone: return "none";
    case FallCause::kLow: return "low";
    case FallCause::kRoll: return "roll";
    case FallCause::kPitch: return "pitch";
    case FallCause::kTrunkContact: return "trunk_contact";
    case FallCause::kUnstable: return "unstable";
  }
  return "none";
}

Vec3 SimBatch::base_position(int id) const {
  const mjtNum* q = data_[id]->qpos + model_.index().root_qpos;
  return {q[0], q[1], q[2]};
}

Vec3 SimBatch::euler(int id) const { return quat_to_euler(data_[id]->qpos + model_.index().root_qpos + 3); }

double SimBatch::measure_base_height(int id) const {
  // above the ground under the trunk: the first surface a downward ray from the trunk meets
  const mjData* d = data_[id];
  const mjModel* m = models_[id];
  const Vec3 p = base_position(id);
  mjtNum pnt[3] = {p.x(), p.y(), p.z()}, dir[3] = {0, 0, -1};
  int geom = -1;
  // the world's geoms are group 0, the robot's group 1 (assets/go1/go1.xml): only the world counts
  const mjtByte world_only[mjNGROUP] = {1, 0, 0, 0, 0, 0};
  const mjtNum dist = mj_ray(m, d, pnt, dir, world_only, 1, model_.index().trunk_body, &geom);
  return dist < 0 ? p.z() : dist;
}

std::array<double, kNumFeet> SimBatch::measure_foot_forces(int id) const {
  const mjModel* m = models_[id];
  const mjData* d = data_[id];
  const RobotIndex& ix = model_.index();
  std::array<double, kNumFeet> f{};
  for (int c = 0; c < d->ncon; ++c) {
    for (int k = 0; k < kNumFeet; ++k) {
      if (d->contact[c].geom1 != ix.foot_geom[k] && d->contact[c].geom2 != ix.foot_geom[k]) continue;
      mjtNum force[6];
      mj_contactForce(m, d, c, force);
      f[k] += std::abs(force[0]);
    }
  }
  return f;
}

std::array<double, kNumJoints> SimBatch::torques(int id) const { return robots_[id].torque; }

void SimBatch::proprioception(int id, float* out) const {
  const mjData* d = data_[id];
  const RobotIndex& ix = model_.index();
  int k = 0;
  for (int j = 0; j < kNumJoints; ++j) out[k++] = static_cast<float>(d->qpos[ix.qpos[j]]);
  for (int j = 0; j < kNumJoints; ++j) out[k++] = static_cast<float>(d->qvel[ix.dof[j]]);
  // feet in the body frame
  const mjtNum* xb = d->xpos + 3 * ix.trunk_body;
  const mjtNum* rb = d->xmat + 9 * ix.trunk_body;  // row-major, world from body
  for (int f = 0; f < kNumFeet; ++f) {
    const mjtNum* xf = d->geom_xpos + 3 * ix.foot_geom[f];
    const double dx = xf[0] - xb[0], dy = xf[1] - xb[1], dz = xf[2] - xb[2];
    for (int a = 0; a < 3; ++a) out[k++] = static_cast<float>(rb[a] * dx + rb[3 + a] * dy + rb[6 + a] * dz);
  }
  const auto forces = foot_forces(id);
  for (int f = 0; f < kNumFeet; ++f) out[k++] = forces[f] > 1.0 ? 1.0f : 0.0f;
  const Vec3 e = euler(id);
  out[k++] = static_cast<float>(e.x());
  out[k++] = static_cast<float>(e.y());
  // the free joint's angular velocity is already in the body frame
  for (int a = 0; a < 3; ++a) out[k++] = static_cast<float>(d->qvel[ix.root_dof + 3 + a]);
  for (int j = 0; j < kNumJoints; ++j) out[k++] = static_cast<float>(robots_[id].last_action[j]);
}

void SimBatch::domain_parameters(int id, float* out) const {
  const DrawnParameters& p = robots_[id].params;
  int k = 0;
  out[k++] = static_cast<float>(p.payload);
  for (int a = 0; a < 3; ++a) out[k++] = static_cast<float>(p.com_offset[a]);
  out[k++] = static_cast<float>(p.friction);
  out[k++] = static_cast<float>(p.restitution);
  for (double s : p.torque_scale) out[k++] = static_cast<float>(s);
}

void SimBatch::motion_state(int id, float* out) const {
  const mjData* d = data_[id];
  const RobotIndex& ix = model_.index();
  const mjtNum* rb = d->xmat + 9 * ix.trunk_body;
  const mjtNum* v = d->qvel + ix.root_dof;  // world-frame linear velocity of the free joint
  for (int a = 0; a < 3; ++a) out[a] = static_cast<float>(rb[a] * v[0] + rb[3 + a] * v[1] + rb[6 + a] * v[2]);
  out[3] = static_cast<float>(base_height(id));
  out[4] = static_cast<float>(euler(id).x());
}

}  // namespace hipan
