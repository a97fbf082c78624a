#include "hipan/tier/physics_tier.h"

#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "hipan/core/error.h"
#include "hipan/core/math.h"
#include "hipan/rl/policy_file.h"

namespace hipan {

void check_dr_preset(const std::string& dr, const std::string& field) {
  if (dr != "train" && dr != "test" && dr != "none") {
    throw UsageError(fmt::format("{}: unknown preset '{}' (known: none, train, test)", field, dr));
  }
}

PhysicsTierConfig PhysicsTierConfig::defaults() {
  PhysicsTierConfig c;
  const auto dir = repository_dir() / "models" / "lowlevel";
  c.policy = dir / "student.safetensors";
  c.motion = dir / "motion_estimator.safetensors";
  c.sim_file = config_dir() / "sim" / "sim.yaml";
  c.dr_file = config_dir() / "sim" / "domain_randomization.yaml";
  return c;
}

void PhysicsTierConfig::read(const ConfigReader& c) {
  if (c.has("low_level")) {
    // a student given by name: its motion estimator beside it, if there is one
    const PhysicsTierConfig given = for_low_level(c.get_string("low_level", ""));
    policy = given.policy, motion = given.motion;
  }
  motion = c.get_string("motion", motion.string());
  sim_file = c.get_string("sim_file", sim_file.string());
  dr_file = c.get_string("dr_file", dr_file.string());
  dr = c.get_string("dr", dr);
  check_dr_preset(dr, c.where("dr"));
  pushes = c.get_bool("pushes", pushes);
  settle_s = c.get_nonnegative("settle_s", settle_s);
  low_level_steps = static_cast<int>(c.get_int("low_level_steps", low_level_steps));
  if (low_level_steps < 1) c.fail("low_level_steps", "a positive count of 50 hz steps per command");
}

PhysicsTierConfig PhysicsTierConfig::for_low_level(const std::filesystem::path& policy) {
  PhysicsTierConfig c = defaults();
  if (policy.empty()) return c;
  c.policy = policy;
  const auto beside = policy.parent_path() / "motion_estimator.safetensors";
  c.motion = std::filesystem::exists(beside) ? beside : std::filesystem::path();
  return c;
}

PhysicsWorld::PhysicsWorld(const World& world, const PhysicsTierConfig& config) : world_(world), config_(config) {
  const LowLevelController probe = LowLevelController::load(1, config_.policy.string(), config_.motion.string());
  policy_ = probe.policy();
  motion_ = probe.motion();
  map_ = probe.action_map();
  sim_ = SimConfig::load(config_.sim_file);
  map_.dt = sim_.decimation * sim_.solver.timestep;
  dr_ = DomainRandomization::load(config_.dr_file, config_.dr);
  if (!config_.pushes) dr_.push_interval = 0;
  model_ = SimModel::build(&world_, sim_.solver);
}

PhysicsWorld::~PhysicsWorld() = default;

LowLevelController PhysicsWorld::controller() const { return LowLevelController(1, map_, policy_, motion_); }

PhysicsTier::PhysicsTier(const PhysicsWorld& world)
    : world_(world), controller_(world.controller()), o_p_(proprioception_layout().size()), offsets_(kNumJoints) {}

PhysicsTier::~PhysicsTier() = default;

double PhysicsTier::dt() const { return world_.dt(); }

double PhysicsTier::ground_at(double x, double y) const { return world_.world().ground_height(x, y); }

std::array<float, 5> PhysicsTier::motion_estimate() const {
  if (controller_.motion() != nullptr) return controller_.motion_estimate(0);
  const std::array<double, 5> x_m = true_motion_state(state_);
  return {static_cast<float>(x_m[0]), static_cast<float>(x_m[1]), static_cast<float>(x_m[2]),
          static_cast<float>(x_m[3]), static_cast<float>(x_m[4])};
}

int64_t PhysicsTier::instabilities() const { return instabilities_ + (sim_ ? sim_->instabilities() : 0); }

void PhysicsTier::reset(double x, double y, double yaw, const Posture& posture, uint64_t seed) {
  // a fresh robot per episode: its parameters (the preset's) and pushes drawn from the episode's seed
  if (sim_) instabilities_ += sim_->instabilities();
  sim_ = std::make_unique<SimBatch>(world_.model(), 1, seed, world_.sim(), world_.dr());
  const double ground = world_.world().ground_height(x, y);
  sim_->set_spawn(0, Vec3(x, y, ground + RobotSpec::go1().nominal_height + 0.04), yaw);
  sim_->reset({0});
  Rng rng(seed, 0x9a17);
  sim_->proprioception(0, o_p_.data());
  controller_.reset(0, rng.uniform(0.0, 2 * kPi), o_p_.data());
  // stand in the start posture until the drop onto the ground has settled
  const Command stand{0, 0, 0, posture.height, posture.roll};
  sim_->set_posture_command(0, posture.height, posture.roll);
  const int settle = static_cast<int>(std::lround(world_.config().settle_s / (world_.sim().decimation * world_.sim().solver.timestep)));
  bool collided = false;
  for (int k = 0; k < settle; ++k) low_level_step(stand, &collided);
  sync(velocities());
}

bool PhysicsTier::low_level_step(const Command& command, bool* collided) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  sim_->proprioception(0, o_p_.data());
  controller_.act(0, o_p_.data(), command, offsets_.data());
  const auto t1 = Clock::now();
  sim_->step(offsets_);
  const auto t2 = Clock::now();
  times_.controller_s += std::chrono::duration<double>(t1 - t0).count();
  times_.physics_s += std::chrono::duration<double>(t2 - t1).count();
  ++times_.low_level_steps;
  // the benchmark's collision: the body against an obstacle, as the body tier counts it (a knee on the
  // ground is not one; the trunk on the ground is a fall)
  *collided = *collided || sim_->obstacle_collided(0);
  return !sim_->fell(0);
}

TierStep PhysicsTier::step(const Command& command) {
  TierStep out;
  sim_->set_posture_command(0, command[3], command[4]);
  std::array<double, 6> sum{};
  int n = 0;
  for (int k = 0; k < world_.config().low_level_steps; ++k) {
    if (!low_level_step(command, &out.collided)) {
      out.fell = true;
      out.fall_cause = fall_cause_name(sim_->fall_cause(0));
      break;
    }
    const Vec2 shove = sim_->obstacle_shove(0);
    out.shove_x += shove.x(), out.shove_y += shove.y();
    const auto v = velocities();
    for (int j = 0; j < 6; ++j) sum[j] += v[j];
    ++n;
  }
  // the velocities over the step, as the body tier reports them (what moved the body in the step),
  // not one instant of the trot's sway
  if (n > 0) {
    for (double& x : sum) x /= n;
    sync(sum);
  } else {
    sync(velocities());
  }
  return out;
}

std::array<double, 6> PhysicsTier::velocities() const {
  float m[5];
  sim_->motion_state(0, m);
  const mjData* d = sim_->data(0);
  const int rd = world_.model().index().root_dof;
  // the free joint's angular velocity is in the body frame
  return {m[0], m[1], m[2], d->qvel[rd + 3], d->qvel[rd + 4], d->qvel[rd + 5]};
}

void PhysicsTier::sync(const std::array<double, 6>& v) {
  const Vec3 p = sim_->base_position(0);
  const Vec3 e = sim_->euler(0);
  float m[5];
  sim_->motion_state(0, m);
  state_.x = p.x(), state_.y = p.y(), state_.z = p.z(), state_.yaw = e.z();
  state_.vx = v[0], state_.vy = v[1], state_.vz = v[2];
  state_.wx = v[3], state_.wy = v[4], state_.wz = v[5];
  state_.height = m[3], state_.roll = e.x(), state_.pitch = e.y();
}

std::array<double, kNumJoints> PhysicsTier::joint_positions() const {
  std::array<double, kNumJoints> q{};
  const mjData* d = sim_->data(0);
  for (int j = 0; j < kNumJoints; ++j) q[j] = d->qpos[sim_->model().index().qpos[j]];
  return q;
}

}  // namespace hipan
