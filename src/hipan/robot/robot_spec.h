// the go1's joints, nominal posture, limits and gains, defined once
// (../shared/reference/unitree-go1.md). joint order follows legged_gym:
// legs FL, FR, RL, RR, each hip (abduction), thigh, calf.
#pragma once

#include <array>
#include <string>

namespace hipan {

inline constexpr int kNumJoints = 12;
inline constexpr int kNumFeet = 4;

struct RobotSpec {
  std::array<std::string, kNumFeet> legs{"FL", "FR", "RL", "RR"};
  std::array<std::string, kNumJoints> joint_names;  // "FL_hip_joint", ...
  std::array<std::string, kNumFeet> foot_geoms;     // "FL_foot", ...
  // nominal standing posture q0: hip +0.1 left / -0.1 right, thigh 0.8 front / 1.0 rear, calf -1.5
  std::array<double, kNumJoints> q0{};
  std::array<double, kNumJoints> q_min{}, q_max{};
  std::array<double, kNumJoints> torque_limit{};  // N m: hip, thigh 23.7; calf 35.55
  double kp{20.0};            // N m / rad (legged_gym, walk-these-ways)
  double kd{0.5};             // N m s / rad
  double action_scale{0.25};  // target = q0 + scale * action
  double nominal_height{0.30};  // m, trunk height at q0

  static const RobotSpec& go1();

  /// Bounds n robots' actions (kNumJoints each) so that every pd target q0 + scale * a lies at
  /// least `margin` rad inside the joint range [q_min, q_max].
  void clamp_to_joint_range(float* actions, int n, double margin) const;
};

}  // namespace hipan
