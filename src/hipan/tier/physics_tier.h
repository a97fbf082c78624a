// the physics tier (SPEC Departures 2): the world's mujoco scene with the
// low-level student in the loop. one 10 hz command is 5 low-level steps
// (50 hz, the controller) and 20 pd steps (200 hz). falls end the episode;
// collisions are contacts of a robot geom other than a foot with the world.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hipan/core/config.h"
#include "hipan/deploy/low_level_controller.h"
#include "hipan/sim/sim_batch.h"
#include "hipan/tier/nav_tier.h"
#include "hipan/world/world.h"

namespace hipan {

class PolicyFile;

/// Refuses a randomisation preset other than none, train and test (configs/sim/domain_randomization.yaml),
/// naming `field` (a flag or a config key).
void check_dr_preset(const std::string& dr, const std::string& field = "--dr");

struct PhysicsTierConfig {
  std::filesystem::path policy;   // the low-level student (default models/lowlevel/student.safetensors)
  std::filesystem::path motion;   // its motion estimator (default beside it; "" for none)
  std::filesystem::path sim_file;  // the simulation's settings (default configs/sim/sim.yaml)
  std::filesystem::path dr_file;   // the randomisation presets (default configs/sim/domain_randomization.yaml)
  std::string dr{"none"};         // the randomisation preset, one of dr_file's
  bool pushes{false};             // the preset's pushes (off unless asked for)
  double settle_s{0.5};           // s of standing in the start posture before the episode's clock starts
  int low_level_steps{5};         // per high-level step: 50 hz under 10 hz
  /// The shipped low level and configs/sim's files, no randomisation.
  static PhysicsTierConfig defaults();
  /// Reads the keys above (policy, motion, sim_file, dr_file, dr, pushes, settle_s,
  /// low_level_steps) over the current values.
  void read(const ConfigReader& c);
  /// The low-level student `policy` (empty: the shipped one) with its motion estimator beside it when
  /// there is one, no randomisation.
  static PhysicsTierConfig for_low_level(const std::filesystem::path& policy);
};

/// What every physics-tier episode in one world shares, built once: the compiled scene, the
/// simulation's settings and the low-level student's weights (read-only across threads).
class PhysicsWorld {
 public:
  /// Refuses a low-level policy file of the wrong kind or shape, and an unknown preset, by name.
  PhysicsWorld(const World& world, const PhysicsTierConfig& config);
  ~PhysicsWorld();
  const World& world() const { return world_; }
  const SimModel& model() const { return *model_; }
  const SimConfig& sim() const { return sim_; }
  const DomainRandomization& dr() const { return dr_; }
  const PhysicsTierConfig& config() const { return config_; }
  /// One high-level step: low_level_steps low-level steps of the simulation's decimation.
  double dt() const { return config_.low_level_steps * sim_.decimation * sim_.solver.timestep; }
  /// A fresh controller for one robot, sharing the loaded weights.
  LowLevelController controller() const;

 private:
  const World& world_;
  PhysicsTierConfig config_;
  std::unique_ptr<SimModel> model_;
  SimConfig sim_;
  DomainRandomization dr_;
  std::shared_ptr<const PolicyFile> policy_, motion_;
  ActionMap map_;
};

/// Where a physics-tier robot's time went, since construction (wall seconds, steady clock).
struct PhysicsTierTimes {
  double physics_s{0};     // SimBatch::step: the pd loop and mj_step
  double controller_s{0};  // the proprioception and the low-level controller's act
  int64_t low_level_steps{0};
};

/// One robot in mujoco, driven at 10 hz through the low-level controller.
class PhysicsTier : public NavTier {
 public:
  explicit PhysicsTier(const PhysicsWorld& world);
  ~PhysicsTier() override;
  std::string name() const override { return "physics"; }
  /// Spawns at rest (q0) above the ground at (x, y), then stands in `posture` for settle_s.
  void reset(double x, double y, double yaw, const Posture& posture, uint64_t seed) override;
  TierStep step(const Command& command) override;
  /// step() for many robots at once, each under its command (issue #46): their low-level passes
  /// run as batches of up to `batch` robots through the student (LowLevelController::act_batch),
  /// and the robots' physics in parallel. The same as each tier's step() up to the student's float
  /// rounding; the batches are cut by position in `tiers`, so the numbers do not depend on the
  /// thread count. Robots in one batch share a student (one PhysicsWorld, or its files).
  static std::vector<TierStep> step_batch(const std::vector<PhysicsTier*>& tiers, const std::vector<Command>& commands,
                                          int batch = 32);
  const TierState& state() const override { return state_; }
  double dt() const override;
  double ground_at(double x, double y) const override;
  /// The low-level student's motion estimator's x_m_hat after the last low-level step (the true
  /// x_m when the tier runs without an estimator).
  std::array<float, 5> motion_estimate() const override;
  /// An impulse on the trunk (SimBatch::add_base_velocity): a shove, or a knock-over in tests.
  void kick(const Vec3& linear, const Vec3& angular) { sim_->add_base_velocity(0, linear, angular); }
  /// Numerical instabilities (the robot reset and counted as a fall) since construction.
  int64_t instabilities() const;
  /// The 12 joint positions now (rad, legged_gym's order): the 3D viewer's legs.
  std::array<double, kNumJoints> joint_positions() const;
  const SimBatch& sim() const { return *sim_; }
  const LowLevelController& controller() const { return controller_; }
  const PhysicsTierTimes& times() const { return times_; }

 private:
  // a high-level step in progress: begin, then per low-level step the controller's offsets into
  // advance (until it says the step is over), then finish
  struct Pending {
    TierStep out;
    std::array<double, 6> sum{};  // the velocities summed over the low-level steps
    double q2{0};                 // ||q - q0||^2 summed over them
    int n{0};
    bool done{false};
  };
  void begin(const Command& command);
  /// The physics of one low-level step under the controller's offsets (12).
  void advance(Pending& p, const float* offsets);
  TierStep finish(Pending& p);
  /// One low-level step alone: the controller's offsets for `command`, then advance.
  void act_and_advance(Pending& p, const Command& command);
  /// The state from the simulation now, with these velocities (vx, vy, vz, wx, wy, wz).
  void sync(const std::array<double, 6>& velocities);
  /// vx, vy, vz (the motion state's, body frame) and the angular velocity (body frame) now.
  std::array<double, 6> velocities() const;
  const PhysicsWorld& world_;
  std::unique_ptr<SimBatch> sim_;
  LowLevelController controller_;
  TierState state_;
  std::vector<float> o_p_;       // (57)
  std::vector<float> offsets_;  // (1 x 12)
  int64_t instabilities_{0};
  PhysicsTierTimes times_;
};

}  // namespace hipan
