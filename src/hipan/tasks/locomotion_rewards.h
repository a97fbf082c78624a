// the low-level reward table (SPEC §4, paper Table "low-level rewards"): every
// term a pure function of the step's quantities, the weights in yaml
// (configs/train/locomotion-teacher.yaml, `rewards:`) beside the table's name.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "hipan/core/config.h"
#include "hipan/robot/robot_spec.h"

namespace hipan {

using JointVec = std::array<double, kNumJoints>;

// --- the terms, as in the table; each returns the unweighted value ---
/// r1: exp(-||[vx^c, vy^c] - v_xy|| / sigma), sigma = 0.25; squared: exp(-||.||^2 / sigma).
double reward_velocity_tracking(double cmd_vx, double cmd_vy, double vx, double vy, double sigma = 0.25,
                                bool squared = false);
/// r2: exp(-|wz^c - wz| / sigma), sigma = 0.25; squared: exp(-|.|^2 / sigma).
double reward_yaw_rate_tracking(double cmd_wz, double wz, double sigma = 0.25, bool squared = false);
/// r3: exp(-|h^c - h| / sigma), sigma = 0.0025; squared: exp(-|h^c - h|^2 / sigma).
double reward_height_tracking(double cmd_h, double h, double sigma = 0.0025, bool squared = false);
/// r4: exp(-|roll^c - roll| / sigma), sigma = 0.05; squared: exp(-|roll^c - roll|^2 / sigma).
double reward_roll_tracking(double cmd_roll, double roll, double sigma = 0.05, bool squared = false);
/// r5: ||a_t - a_{t-1}||^2.
double reward_action_rate(const JointVec& a, const JointVec& a1);
/// r6: ||a_t - 2 a_{t-1} + a_{t-2}||^2.
double reward_smooth_action(const JointVec& a, const JointVec& a1, const JointVec& a2);
/// r7: |pitch|.
double reward_body_orientation(double pitch);
/// r8: w8 |v_z|^2 + w9 ||w_xy||^2.
double reward_body_velocity(double vz, double wx, double wy, double w8, double w9);
/// r9: w10 ||qdot||^2 + w11 ||qddot||^2, qddot = (qdot - qdot_prev) / dt.
double reward_smooth_joint(const JointVec& qd, const JointVec& qd_prev, double dt, double w10, double w11);
/// r10: ||tau||^2.
double reward_torque(const JointVec& tau);
/// r11 and r12: indicators.
inline double reward_indicator(bool flag) { return flag ? 1.0 : 0.0; }
/// r13 (ours, legged_gym's feet_air_time; not in the paper's table): at each foot's touch-down,
/// its air time minus `target`, summed over the feet, while the planar command is above `min_command`.
double reward_feet_air_time(const std::array<double, kNumFeet>& air_time, const std::array<uint8_t, kNumFeet>& touchdown,
                            double cmd_vx, double cmd_vy, double target = 0.5, double min_command = 0.1);

inline constexpr int kNumLocoTerms = 13;
/// r5..r12 are the table's penalties (scaled by the penalty curriculum); r1..r4 and r13 are not.
inline constexpr bool is_penalty_term(int k) { return k >= 4 && k < 12; }
/// The terms' names, as logged: "r1_velocity", ...
const std::array<const char*, kNumLocoTerms>& locomotion_term_names();

/// What one step of one robot offers the reward.
struct LocoStep {
  std::array<double, 5> cmd{};  // vx, vy, wz, h, roll
  std::array<double, 3> v_body{}, w_body{};  // base linear and angular velocity in the body frame
  double height{0}, roll{0}, pitch{0};
  JointVec action{}, action_prev{}, action_prev2{};
  JointVec qd{}, qd_prev{};
  JointVec torque{};
  bool joint_limit{false}, collision{false};
  std::array<double, kNumFeet> air_time{};      // s in the air before this step's touch-downs
  std::array<uint8_t, kNumFeet> touchdown{};    // the foot touched down this step
};

struct LocoRewardConfig {
  // the paper's table (low-level rewards): w1..w7, w10-w12 per term, r8 and r9 carrying inner
  // weights, r1..r4's kernels, and ours r13 (feet air time): written once, in
  // configs/rewards/locomotion.yaml (paper())
  std::array<double, kNumLocoTerms> weights{};
  double w8{0}, w9{0}, w10{0}, w11{0};
  std::array<double, 4> sigma{};  // r1..r4 kernels
  // r3 and r4 as exp(-err^2 / sigma) (legged_gym's form) instead of the table's exp(-|err| / sigma):
  // with |err| / 0.0025 a height 3 cm off earns e^-12, so crouching is never rewarded (docs/history/training-log.md)
  bool squared_posture_kernels{false};
  // r1 and r2 the same way (legged_gym's tracking_sigma form), a candidate for v8 (issue #19): under
  // the table's kernels v7's walk earns 5-17 % more than trotting in place (`hipan eval
  // reward-margin`; docs/history/training-log.md, "v8j")
  bool squared_tracking_kernels{false};
  double dt{0.02};            // the policy step
  bool scale_by_dt{true};     // legged_gym multiplies every term by dt
  bool only_positive{true};   // legged_gym's only_positive_rewards: the sum is clipped at 0
  // the penalty curriculum (Hwangbo et al. 2019): r5..r12 are scaled by k, k_0 = start and
  // k <- k^decay per 24-step update, i.e. k(t) = start^(decay^(t / 24)) after t policy steps
  double penalty_start{0.05};
  double penalty_decay{0.997};
  // r13's thresholds (SPEC Departures 7; legged_gym's feet_air_time): the air time a touch-down is
  // paid against, s, and the planar command below which it pays nothing, m/s
  double air_time_target{0.5};
  double air_time_min_command{0.1};
  // r11's "beyond its limit", rad past the joint's range (0: the table's, any excess; issue #45: a
  // crouch's calf rests on its stop, whose soft constraint lets it past by the load's share)
  double joint_limit_tolerance{0};

  /// The table: configs/rewards/locomotion.yaml, every weight required.
  static const LocoRewardConfig& paper();
  /// paper(), with the fields `c` (a run's env.rewards) changes.
  static LocoRewardConfig from_config(const ConfigReader& c);
};

/// The weighted terms (times dt when scaled) of one step; their sum, clipped when only_positive,
/// is the reward.
struct LocoReward {
  std::array<double, kNumLocoTerms> terms{};
  double total{0};
};
/// penalty_scale: the curriculum's k (1 = the table's weights).
LocoReward locomotion_reward(const LocoStep& s, const LocoRewardConfig& c, double penalty_scale = 1.0);
/// k after `steps` policy steps of each robot.
double penalty_scale(const LocoRewardConfig& c, int64_t steps);

}  // namespace hipan
