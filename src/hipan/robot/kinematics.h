// the go1's leg kinematics (../shared/reference/unitree-go1.md), closed form: where each foot's
// centre lies in the trunk's frame for given joint angles. a robot has no simulator to ask, so the
// low level's o_p (feet_body) is written from this on board (deploy/robot_proprioception.h); the
// simulation's own (SimBatch::proprioception, from mujoco) agrees with it (tests/robot).
#pragma once

#include <array>

#include "hipan/core/math.h"
#include "hipan/robot/robot_spec.h"

namespace hipan {

/// The legs' geometry: the hip's place on the trunk, the thigh's offset from the hip, the calf's and
/// the foot's lengths. Legs in legged_gym's order, FL, FR, RL, RR.
struct LegGeometry {
  double hip_x{0.1881}, hip_y{0.04675};  // m: +front / -rear, +left / -right
  double thigh_y{0.08};                  // m: the thigh's offset from the hip, +left / -right
  double thigh_length{0.213}, calf_length{0.213};  // m: knee below the thigh joint, foot centre below the knee
  static const LegGeometry& go1();
};

/// The foot's centre of leg `leg` (0..3: FL, FR, RL, RR) in the trunk's frame, for its hip
/// (abduction about x), thigh and calf (both about y) angles.
Vec3 foot_in_body(const LegGeometry& g, int leg, double hip, double thigh, double calf);

/// The four feet (x, y, z each, o_p's feet_body order) for joint angles q (legged_gym's order).
std::array<double, 3 * kNumFeet> feet_in_body(const LegGeometry& g, const std::array<double, kNumJoints>& q);

/// (roll, pitch, yaw) of the trunk's orientation R = Rz(yaw) Ry(pitch) Rx(roll) from its unit
/// quaternion (w, x, y, z): the simulation's free joint and a robot's imu alike.
Vec3 euler_xyz_of_quaternion(double w, double x, double y, double z);

}  // namespace hipan
