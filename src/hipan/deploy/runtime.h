// the on-board runtime (issue #48): one robot, one thread, driven by a tick at the pd command rate
// (200 hz). each tick it runs the safety layer over the newest joint state and imu sample; every
// 4th tick (50 hz) the low-level controller turns the command and o_p into pd targets; every 20th
// (10 hz) the high level turns the newest depth frame, odometry and goal into the command. the
// node's callbacks (ros, or `hipan sim serve`'s simulated robot) only hand it the newest inputs
// with their arrival times; a tick never blocks.
//
// one process, not two: the command passes in memory, so no transport adds latency or a failure
// mode between the levels, and the safety layer sees both levels' inputs on one clock. the high
// level's step (0.31 ms) fits inside a 5 ms tick (docs/PERFORMANCE.md).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "hipan/core/config.h"
#include "hipan/core/math.h"
#include "hipan/deploy/high_level_obs.h"
#include "hipan/deploy/input_checks.h"
#include "hipan/deploy/low_level_controller.h"
#include "hipan/deploy/robot_proprioception.h"
#include "hipan/deploy/safety.h"

namespace hipan {

struct RuntimeConfig {
  double tick_hz{200};       // the pd command rate (the safety layer's)
  int low_level_every{4};    // ticks a low-level step: 50 hz (SPEC §4)
  int high_level_every{20};  // ticks a high-level step: 10 hz (SPEC §5)
  double goal_radius{0.2};   // m: reached (SPEC §7)
  double max_goal_distance{30.0};  // m: a farther goal is refused (the benchmark's longest task)
  // the time a goal may take: time_base + time_per_m x its straight-line distance (the evaluation's
  // limit counts the shortest path, which a robot does not know; 8 s/m covers its detours)
  double time_base{30.0}, time_per_m{8.0};
  double odometry_stale_s{0.2};  // s: older odometry stops the high level (a safe stand)
  SafetyConfig safety;

  /// The yaml block (every key optional; `safety` as SafetyConfig's, else configs/deploy/safety.yaml),
  /// bounds checked by name.
  static RuntimeConfig from_config(const ConfigReader& c);
  /// configs/deploy/runtime.yaml.
  static RuntimeConfig load_default();
};

/// What the runtime hands the high level every 10 hz step.
struct HighLevelFrame {
  double time{0};        // s since the goal was set
  HighLevelInput input;  // the imu's roll, pitch and rates, c_{t-1}, the goal in the body frame, x_m_hat
  const float* depth{nullptr};  // metres (height x width, row-major), 0 where there is no return
  int width{0}, height{0};
  double odom_x{0}, odom_y{0}, odom_yaw{0};  // the pose in the odometry frame
};

/// The high level behind the runtime: a navigator (nav/runtime_navigator.h adapts one) or a test's.
class HighLevelPolicy {
 public:
  virtual ~HighLevelPolicy() = default;
  /// A new goal (the odometry frame's): `start` the pose (x, y, yaw) it is set from; the memory cleared.
  virtual void reset(const Vec3& start, Vec2 goal) = 0;
  virtual Command act(const HighLevelFrame& frame) = 0;
};

enum class GoalStatus { kIdle, kNavigating, kReached, kTimedOut, kStopped };
const char* goal_status_name(GoalStatus s);  // "idle", "navigating", "reached", "timed-out", "stopped"

/// The runtime's state for the node's status topic.
struct RuntimeStatus {
  GoalStatus goal{GoalStatus::kIdle};
  std::string reason;                 // why the goal or the high level stopped ("" when navigating)
  SafetyMode safety{SafetyMode::kSoftStart};
  std::string safety_reason;
  Command command{};                  // the low level's command now
  int64_t ticks{0}, low_level_steps{0}, high_level_steps{0};
  int64_t refused_inputs{0};          // inputs refused (their reasons logged through last_refusal)
  std::string last_refusal;
};

/// The high level's latency over its recent steps (the last 1024): from the arrival of the depth
/// frame a step used to its command (the frame's age at the step plus the step's compute), and the
/// compute alone; medians and 99th percentiles, ms.
struct LatencySummary {
  int steps{0};
  double median_ms{0}, p99_ms{0}, compute_median_ms{0}, compute_p99_ms{0};
};

/// What to send to the robot this tick (the safety layer's output).
struct JointCommand {
  std::array<double, kNumJoints> q{};  // pd targets, rad
  double kp{0}, kd{0};
  bool send{false};                    // false: a dry run, command nothing
};

class OnboardRuntime {
 public:
  /// `controller` holds one robot (a low-level student); `policy` the high level.
  OnboardRuntime(const RuntimeConfig& config, LowLevelController controller, std::unique_ptr<HighLevelPolicy> policy,
                 const RobotSpec& robot = RobotSpec::go1());

  // the inputs, each with its arrival time `at` (s, the runtime's monotonic clock) and, where the
  // message has one, its stamp; out-of-order stamps are refused
  void on_joints(const std::array<double, kNumJoints>& q, const std::array<double, kNumJoints>& qd,
                 const std::array<double, kNumFeet>& foot_force, double stamp, double at);
  /// The imu: its orientation as roll and pitch (robot/kinematics: euler_xyz_of_quaternion), its rates.
  void on_imu(double roll, double pitch, const std::array<double, 3>& angular_velocity, double stamp, double at);
  /// A depth frame in metres (depth_to_metres); refused when its size changes.
  void on_depth(const std::vector<float>& metres, int width, int height, double stamp, double at);
  /// The odometry: the pose in its frame, the body-frame linear velocity (the teacher's x_m; the
  /// student reads the low level's x_m_hat instead).
  void on_odometry(double x, double y, double yaw, const std::array<double, 3>& velocity_body, double stamp, double at);
  /// A goal in the odometry frame; refused (the reason returned and logged) when not finite, too
  /// far or without odometry. A new goal restarts the high level.
  InputCheck set_goal(Vec2 goal, double at);
  /// The operator's stop: the goal dropped, the robot stands.
  void stop(const std::string& reason);

  /// One tick at `now`: the high level and the low level when theirs is due, then the safety layer.
  const JointCommand& tick(double now);
  const RuntimeStatus& status() const { return status_; }
  LatencySummary latency() const;
  const SafetyLayer& safety() const { return safety_; }

 private:
  void refuse(const std::string& what, const InputCheck& why);
  void high_level_step(double now);
  void low_level_step();
  void end_goal(GoalStatus status, const std::string& reason);

  RuntimeConfig config_;
  LowLevelController controller_;
  std::unique_ptr<HighLevelPolicy> policy_;
  const RobotSpec& robot_;
  SafetyLayer safety_;
  RuntimeStatus status_;
  JointCommand out_;
  // the newest inputs and their arrival times (< 0: none yet)
  RobotMeasurement measured_;
  double joints_at_{-1}, imu_at_{-1}, depth_at_{-1}, odometry_at_{-1}, command_at_{-1};
  StampOrder joints_order_, imu_order_, depth_order_, odometry_order_;
  std::vector<float> depth_;
  int depth_width_{0}, depth_height_{0};
  double odom_x_{0}, odom_y_{0}, odom_yaw_{0};
  std::array<double, 3> velocity_body_{};
  // the goal, the command and the low level's state
  Vec2 goal_{0, 0};
  double goal_set_at_{0}, goal_deadline_{0};
  Command command_{}, previous_command_{};
  bool controller_started_{false}, high_level_first_{true};
  std::array<double, kNumJoints> target_{}, previous_action_{};
  std::vector<float> o_p_, offsets_;
  // the high level's recent latencies and computes (s), rings of kLatencySteps
  static constexpr int kLatencySteps = 1024;
  std::vector<double> latency_s_, compute_s_;
  int latency_next_{0};
};

}  // namespace hipan
