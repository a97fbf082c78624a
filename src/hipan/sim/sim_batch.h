// n go1s in one world: one shared compiled model, one mjData per robot (the
// robots never meet: each lives in its own copy of the world). pd control at
// the physics rate, domain randomisation per episode, proprioception and the
// privileged state, falls and numerical trouble handled per robot.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "hipan/core/config.h"
#include "hipan/core/rng.h"
#include "hipan/sim/scene.h"

namespace hipan {

/// One domain-randomisation preset (SPEC §6): each parameter ~ U(lo, hi).
struct DomainRandomization {
  std::string name{"none"};
  std::array<double, 2> payload{0, 0};       // kg, on the trunk
  std::array<double, 2> com_offset{0, 0};    // m, each axis
  std::array<double, 2> friction{0.8, 0.8};  // foot and leg friction
  std::array<double, 2> restitution{0, 0};   // mapped to the contact damping ratio
  std::array<double, 2> torque_scale{1, 1};  // per motor
  double push_interval{10.0};                // s between pushes (paper §IV-D); <= 0 disables
  double push_velocity{0.5};                 // m/s: the impulse's planar velocity change, each axis ~ U(-v, v)
  // shoves (ours, issue #45): what a shoulder brushing a wall gives, a sideways (body y) velocity
  // change of U(v/2, v) and a yaw-rate change of U(-w, w), either side, every shove_interval s
  double shove_interval{0.0};                // s; <= 0 disables
  double shove_velocity{0.0};                // m/s
  double shove_yaw_rate{0.0};                // rad/s

  /// Loads preset `name` from a yaml of presets (configs/sim/domain_randomization.yaml).
  static DomainRandomization load(const std::filesystem::path& file, const std::string& name);
};

/// What a robot's episode drew.
struct DrawnParameters {
  double payload{0};
  Vec3 com_offset{Vec3::Zero()};
  double friction{0.8};
  double restitution{0};
  std::array<double, kNumJoints> torque_scale{};
};

struct FallLimits {
  double min_height{0.05};   // m: trunk below this above the ground is a fall
  double roll_margin{0.8};   // rad beyond the band from upright to the commanded roll
  double max_pitch{1.0};     // rad
  bool trunk_contact{true};  // the trunk touching the world is a fall
  // with trunk_contact: the trunk touching a box (an obstacle) is one too; false: the ground only
  // (legged_gym's base contact with its terrain), so a robot that brushes or bumps a wall walks on
  // and learns to (the low level's training among obstacles, issue #45)
  bool trunk_obstacle_contact{true};
  bool operator==(const FallLimits&) const = default;
};

/// Why a robot fell (the first limit it crossed, in this order): the trunk too low, rolled or pitched
/// beyond the limits, or the trunk touching the world while upright (FallLimits::trunk_contact:
/// legged_gym's base contact, which on the navigation tiers is a shoulder brushing a wall), or a
/// numerical instability (the robot reset and counted as a fall).
enum class FallCause : uint8_t { kNone, kLow, kRoll, kPitch, kTrunkContact, kUnstable };
inline constexpr int kNumFallCauses = 6;
/// "none", "low", "roll", "pitch", "trunk_contact", "unstable".
const char* fall_cause_name(FallCause cause);

struct SimConfig {
  SolverConfig solver;
  int decimation{4};  // physics steps per policy step: 50 hz policy at dt = 0.005
  FallLimits falls;
  double max_joint_velocity{100.0};  // rad/s: beyond this the state is unstable

  static SimConfig from_config(const ConfigReader& c);
  /// Loads configs/sim/sim.yaml (or the given file).
  static SimConfig load(const std::filesystem::path& file);
};

/// A robot state to set directly (curricula, tests).
struct RobotState {
  Vec3 position{0, 0, 0.32};
  double roll{0}, pitch{0}, yaw{0};
  std::array<double, kNumJoints> q{};
  Vec3 linear_velocity{Vec3::Zero()};  // world frame
};

class SimBatch {
 public:
  SimBatch(const SimModel& model, int num_robots, uint64_t seed, const SimConfig& config = {},
           const DomainRandomization& dr = {});
  ~SimBatch();
  // it owns its robots' mjModel and mjData: a copy would free them twice (issue #23)
  SimBatch(const SimBatch&) = delete;
  SimBatch& operator=(const SimBatch&) = delete;

  int size() const { return static_cast<int>(data_.size()); }
  const SimModel& model() const { return model_; }

  /// Resets robots: draws new parameters and puts them at their spawn (standing at q0).
  void reset(const std::vector<int>& ids);
  void set_spawn(int id, const Vec3& position, double yaw);
  void set_state(int id, const RobotState& state);
  /// An impulse on the trunk: adds to its velocity (linear: world frame, m/s; angular: body frame,
  /// rad/s), as the pushes do.
  void add_base_velocity(int id, const Vec3& linear, const Vec3& angular);
  /// The commanded posture, so a commanded low body is not a fall.
  void set_posture_command(int id, double height, double roll);

  /// One policy step: actions (num_robots x 12) are the joint offsets a (targets q0 + scale a).
  /// NaN actions are refused. Robots that fall or go unstable are flagged (and unstable ones reset).
  void step(const std::vector<float>& actions);
  /// One physics step (solver.timestep, 200 hz) of robot `id` towards explicit pd targets (rad)
  /// with the gains given, as a robot's motor controller runs them (issue #48's runtime behind
  /// `hipan sim serve`). Non-finite targets or gains are refused; an unstable state resets the
  /// robot, counts and returns false.
  bool step_pd(int id, const std::array<double, kNumJoints>& targets, double kp, double kd);

  // --- per-robot state after a step ---
  /// o_p (57): q, qdot, feet in the body frame (4x3), contacts (4), roll, pitch,
  /// body angular velocity, previous action (SPEC §4).
  void proprioception(int id, float* out) const;
  /// x_m (5): body linear velocity in the body frame, height above the ground, world roll.
  void motion_state(int id, float* out) const;
  /// The randomised parameters as the teacher's x_d sees them (18): payload, com offset (3),
  /// friction, restitution, torque scale (12). The height scan, the rest of x_d, comes from sense/.
  void domain_parameters(int id, float* out) const;
  /// The trunk above the first world surface under it (measured once per step).
  double base_height(int id) const { return robots_[id].height; }
  Vec3 base_position(int id) const;
  Vec3 euler(int id) const;  // roll, pitch, yaw
  /// Each foot's normal contact force, N (measured once per step).
  std::array<double, kNumFeet> foot_forces(int id) const { return robots_[id].foot_force; }
  std::array<double, kNumJoints> torques(int id) const;
  bool collided(int id) const { return robots_[id].collision; }
  /// A robot geom other than a foot touches an obstacle (not the ground): the navigation
  /// benchmark's collision, counted as the body tier counts its body against the boxes.
  bool obstacle_collided(int id) const { return robots_[id].obstacle_collision; }
  /// The planar velocity change (world frame, m/s) the obstacles' contact forces gave the robot over
  /// the last step: their impulse over its mass (the shove of a collision; issue #45).
  Vec2 obstacle_shove(int id) const { return robots_[id].obstacle_impulse / robots_[id].mass; }
  bool joint_limit(int id) const { return robots_[id].joint_limit; }
  bool fell(int id) const { return robots_[id].fall_cause != FallCause::kNone; }
  /// Why it fell (kNone while it stands).
  FallCause fall_cause(int id) const { return robots_[id].fall_cause; }
  const DrawnParameters& parameters(int id) const { return robots_[id].params; }
  /// Count of robots reset for numerical instability since construction.
  int64_t instabilities() const { return instabilities_; }
  const mjData* data(int id) const { return data_[id]; }
  const mjModel* robot_model(int id) const { return models_[id]; }

 private:
  struct Robot {
    Rng rng;
    DrawnParameters params;
    std::array<double, kNumJoints> target{}, last_action{}, torque{};
    Vec3 spawn{0, 0, 0.32};
    double spawn_yaw{0};
    double command_roll{0}, command_height{0.3};
    double time_since_push{0};
    double time_since_shove{0};
    double mass{12.0};                    // kg, the robot's bodies with this episode's payload
    Vec2 obstacle_impulse{Vec2::Zero()};  // N s over the last step, world xy
    bool collision{false}, obstacle_collision{false}, joint_limit{false};
    FallCause fall_cause{FallCause::kNone};  // kNone: standing (fell() is its negation)
    // measured once per state (update_flags): the ground ray and the feet's contact forces
    double height{0};
    std::array<double, kNumFeet> foot_force{};
  };
  void reset_one(int id);
  void physics_step(int id, double kp, double kd);
  /// After every change of state: the contacts' flags, the ground ray, the foot forces, the fall.
  void update_flags(int id);
  bool unstable(int id) const;
  double measure_base_height(int id) const;
  std::array<double, kNumFeet> measure_foot_forces(int id) const;

  const SimModel& model_;
  SimConfig config_;
  DomainRandomization dr_;
  std::vector<mjModel*> models_;  // a copy per robot for its randomised parameters
  std::vector<mjData*> data_;
  std::vector<Robot> robots_;
  std::vector<uint8_t> unstable_;  // (num_robots) scratch of step(), allocated once
  int64_t instabilities_{0};
};

}  // namespace hipan
