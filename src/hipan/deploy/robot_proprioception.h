// the low level's o_p (57, proprioception_layout) from what a robot measures (issue #48): joint
// encoders, the feet's force sensors and the imu. the feet in the body frame come from the leg
// kinematics (robot/kinematics.h), as the simulation's come from mujoco; a contact is a foot force
// over the threshold the simulation uses (1 N). the runtime writes o_p through here on a robot and
// behind `hipan sim serve`, so the controller sees the same numbers either way.
#pragma once

#include <array>

#include "hipan/robot/kinematics.h"
#include "hipan/robot/robot_spec.h"

namespace hipan {

/// One joint-and-imu sample of a robot.
struct RobotMeasurement {
  std::array<double, kNumJoints> q{}, qd{};  // rad, rad/s, legged_gym's order
  std::array<double, kNumFeet> foot_force{};  // N, each foot's normal force (FL, FR, RL, RR)
  double roll{0}, pitch{0};                   // rad, world roll and pitch (robot/kinematics: euler_xyz_of_quaternion of the imu)
  std::array<double, 3> angular_velocity{};   // rad/s, the body frame's (the gyro)
};

/// A foot force above this is a contact (SimBatch's threshold).
inline constexpr double kContactForce = 1.0;

/// Writes o_p (57): q, qdot, the feet in the body frame, the contacts, roll and pitch, the body
/// rates, and `previous_action` (12: the controller's last Delta q / action scale, as SimBatch
/// keeps it).
void write_robot_proprioception(const RobotMeasurement& m, const std::array<double, kNumJoints>& previous_action,
                                float* o_p, const LegGeometry& legs = LegGeometry::go1());

}  // namespace hipan
