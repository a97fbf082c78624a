// the safety layer between the low level's pd targets and a robot (issue #48): torch-free, one
// robot, called at the pd command rate (200 hz or more) by the robot runtime and by the
// simulation behind the same interface. Its rules, in the order it applies them each tick:
//   - a soft start: from the measured joints to the nominal stance q0 over soft_start_s, before
//     the policy acts;
//   - a tilt stop: |roll| or |pitch| beyond tilt_limit damps (kp 0), and the robot lies down;
//     latched until reset();
//   - a watchdog: a stale joint state or imu (> 20 ms), a stale depth frame (> 200 ms), a stale
//     or missing command holds the stance q0, then damps after hold_s (latched); fresh inputs
//     again during the hold give the policy back;
//   - the targets clamped inside the joint range, their rate of change limited, and the pd torque
//     kp (q* - q) - kd q' kept within the motors' limits (the target pulled towards q);
//   - a dry run: everything computed, nothing commanded (SafetyOutput::send false).
// Bounds: configs/deploy/safety.yaml (docs/deployment.md).
#pragma once

#include <array>
#include <string>

#include "hipan/core/config.h"
#include "hipan/robot/robot_spec.h"

namespace hipan {

struct SafetyConfig {
  double soft_start_s{2.0};         // s: measured joints to q0
  double tilt_limit{0.8};           // rad: |roll| or |pitch| beyond it damps
  double joints_stale_s{0.02};      // s: the newest joint state's age that holds the stance
  double imu_stale_s{0.02};         // s: the imu's
  double depth_stale_s{0.2};        // s: the depth frame's
  double command_stale_s{0.3};      // s: the high level's command (10 hz) or the low level's targets
  double hold_s{1.0};               // s: the stance held before the damping
  double target_margin{0.05};       // rad: targets this far inside [q_min, q_max]
  double max_target_rate{10.0};     // rad/s: a target's largest change
  double torque_fraction{1.0};      // of RobotSpec::torque_limit that the pd torque may reach
  double damp_kd{1.0};              // N m s / rad: the damping's gain (kp 0)
  bool dry_run{false};              // compute everything, command nothing

  /// The yaml block (every key optional, over the defaults above); bounds checked by name.
  static SafetyConfig from_config(const ConfigReader& c);
  /// configs/deploy/safety.yaml.
  static SafetyConfig load_default();
};

enum class SafetyMode { kSoftStart, kRun, kHold, kDamp };
const char* safety_mode_name(SafetyMode m);  // "soft-start", "run", "hold", "damp"

/// One tick's inputs: the robot's measurements and the ages of what the runtime last received.
struct SafetyInput {
  double now{0};  // s, monotonic
  std::array<double, kNumJoints> q{}, qd{};  // measured joint positions (rad) and velocities (rad/s)
  double roll{0}, pitch{0};                  // rad, from the imu
  // the arrival time (s, the same clock) of the newest joint state, imu sample, depth frame and
  // command; < 0: none yet
  double joints_at{-1}, imu_at{-1}, depth_at{-1}, command_at{-1};
  bool has_target{false};                    // the low level produced a target this tick
  std::array<double, kNumJoints> target{};   // its pd targets (rad)
};

struct SafetyOutput {
  SafetyMode mode{SafetyMode::kSoftStart};
  std::string reason;                        // why the mode is what it is ("" in kRun)
  std::array<double, kNumJoints> target{};   // pd targets to command (rad)
  double kp{0}, kd{0};                       // the gains to command them with
  bool send{false};                          // false in a dry run: nothing is commanded
  int clamped{0}, rate_limited{0}, torque_limited{0};  // joints each bound moved this tick
};

class SafetyLayer {
 public:
  explicit SafetyLayer(const SafetyConfig& config = {}, const RobotSpec& robot = RobotSpec::go1());
  /// One tick: the mode, then the targets through the bounds.
  const SafetyOutput& step(const SafetyInput& in);
  const SafetyOutput& last() const { return out_; }
  SafetyMode mode() const { return out_.mode; }
  /// Back to a soft start (after a latched damp: the operator's decision).
  void reset();

 private:
  // the first stale input's name, or "" when all are fresh
  std::string stale(const SafetyInput& in) const;
  void bound_targets(const SafetyInput& in, std::array<double, kNumJoints> want);

  SafetyConfig config_;
  const RobotSpec& robot_;
  SafetyOutput out_;
  bool started_{false};
  double start_time_{0}, hold_since_{0}, last_time_{0};
  std::array<double, kNumJoints> start_q_{}, last_target_{};
};

}  // namespace hipan
