#include "hipan/tier/physics_tier.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "hipan/core/error.h"
#include "hipan/core/math.h"
#include "hipan/core/parallel.h"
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
  Pending settling;  // its collisions and falls are not the episode's
  for (int k = 0; k < settle; ++k) act_and_advance(settling, stand);
  sync(velocities());
}

void PhysicsTier::act_and_advance(Pending& p, const Command& command) {
  const auto t0 = std::chrono::steady_clock::now();
  sim_->proprioception(0, o_p_.data());
  controller_.act(0, o_p_.data(), command, offsets_.data());
  times_.controller_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  advance(p, offsets_.data());
}

TierStep PhysicsTier::step(const Command& command) {
  Pending p;
  begin(command);
  for (int k = 0; k < world_.config().low_level_steps && !p.done; ++k) act_and_advance(p, command);
  return finish(p);
}

std::vector<TierStep> PhysicsTier::step_batch(const std::vector<PhysicsTier*>& tiers, const std::vector<Command>& commands,
                                              int batch) {
  require(tiers.size() == commands.size(), "PhysicsTier::step_batch", "one command a tier");
  require(batch >= 1, "PhysicsTier::step_batch", "a batch of at least one robot");
  const int n = static_cast<int>(tiers.size()), P = proprioception_layout().size();
  std::vector<Pending> pending(n);
  int steps = 0;
  for (int i = 0; i < n; ++i) {
    tiers[i]->begin(commands[i]);
    steps = std::max(steps, tiers[i]->world_.config().low_level_steps);
  }
  std::vector<int> live;
  std::vector<float> o_p, offsets;
  std::vector<Command> live_commands;
  std::vector<std::array<int, 2>> chunks;  // [first, last) positions in `live`
  for (int k = 0; k < steps; ++k) {
    live.clear(), live_commands.clear(), chunks.clear();
    for (int i = 0; i < n; ++i) {
      if (!pending[i].done && k < tiers[i]->world_.config().low_level_steps) live.push_back(i);
    }
    if (live.empty()) break;
    const int m = static_cast<int>(live.size());
    o_p.resize(static_cast<size_t>(m) * P), offsets.resize(static_cast<size_t>(m) * kNumJoints);
    // the robots grouped by their student (each PhysicsWorld loads its own), in order within a
    // group, and each group cut into batches: by position alone, not by the pool
    std::stable_sort(live.begin(), live.end(), [&](int a, int b) {
      const LowLevelController &ca = tiers[a]->controller_, &cb = tiers[b]->controller_;
      return std::make_pair(ca.policy().get(), ca.motion().get()) < std::make_pair(cb.policy().get(), cb.motion().get());
    });
    for (int j = 0; j < m; ++j) live_commands.push_back(commands[live[j]]);
    for (int j = 0; j < m; ++j) {
      const LowLevelController& c = tiers[live[j]]->controller_;
      const bool same = !chunks.empty() && j - chunks.back()[0] < batch &&
                        c.policy() == tiers[live[chunks.back()[0]]]->controller_.policy() &&
                        c.motion() == tiers[live[chunks.back()[0]]]->controller_.motion();
      if (same) {
        chunks.back()[1] = j + 1;
      } else {
        chunks.push_back({j, j + 1});
      }
    }
    parallel_for(static_cast<int64_t>(chunks.size()), [&](int64_t c) {
      const auto t0 = std::chrono::steady_clock::now();
      const auto [a, b] = chunks[c];
      std::vector<LowLevelController::Slot> slots;
      for (int j = a; j < b; ++j) {
        tiers[live[j]]->sim_->proprioception(0, o_p.data() + static_cast<size_t>(j) * P);
        slots.push_back({&tiers[live[j]]->controller_, 0});
      }
      LowLevelController::act_batch(slots, o_p.data() + static_cast<size_t>(a) * P, live_commands.data() + a,
                                    offsets.data() + static_cast<size_t>(a) * kNumJoints);
      // the batch's time, shared out over its robots
      const double share = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / (b - a);
      for (int j = a; j < b; ++j) tiers[live[j]]->times_.controller_s += share;
    });
    parallel_for(m, [&](int64_t j) {
      tiers[live[j]]->advance(pending[live[j]], offsets.data() + static_cast<size_t>(j) * kNumJoints);
    });
  }
  std::vector<TierStep> out;
  out.reserve(n);
  for (int i = 0; i < n; ++i) out.push_back(tiers[i]->finish(pending[i]));
  return out;
}

void PhysicsTier::begin(const Command& command) { sim_->set_posture_command(0, command[3], command[4]); }

void PhysicsTier::advance(Pending& p, const float* offsets) {
  const auto t0 = std::chrono::steady_clock::now();
  if (offsets != offsets_.data()) std::copy_n(offsets, kNumJoints, offsets_.begin());
  sim_->step(offsets_);
  times_.physics_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++times_.low_level_steps;
  // the benchmark's collision: the body against an obstacle, as the body tier counts it (a knee on the
  // ground is not one; the trunk on the ground is a fall)
  p.out.collided = p.out.collided || sim_->obstacle_collided(0);
  if (sim_->fell(0)) {
    p.out.fell = true;
    p.out.fall_cause = fall_cause_name(sim_->fall_cause(0));
    p.done = true;
    return;
  }
  const Vec2 shove = sim_->obstacle_shove(0);
  p.out.shove_x += shove.x(), p.out.shove_y += shove.y();
  const auto v = velocities();
  for (int j = 0; j < 6; ++j) p.sum[j] += v[j];
  const auto q = joint_positions();
  const auto& q0 = RobotSpec::go1().q0;
  for (int j = 0; j < kNumJoints; ++j) p.q2 += (q[j] - q0[j]) * (q[j] - q0[j]);
  ++p.n;
}

TierStep PhysicsTier::finish(Pending& p) {
  // the velocities over the step, as the body tier reports them (what moved the body in the step),
  // not one instant of the trot's sway
  if (p.n > 0) {
    for (double& x : p.sum) x /= p.n;
    p.out.joint_deviation_sq = p.q2 / p.n;
    sync(p.sum);
  } else {
    sync(velocities());
  }
  return p.out;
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
