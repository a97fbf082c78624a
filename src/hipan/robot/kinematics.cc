#include "hipan/robot/kinematics.h"

#include <algorithm>
#include <cmath>

namespace hipan {

const LegGeometry& LegGeometry::go1() {
  static const LegGeometry g;
  return g;
}

Vec3 foot_in_body(const LegGeometry& g, int leg, double hip, double thigh, double calf) {
  const double front = leg < 2 ? 1.0 : -1.0, left = leg % 2 == 0 ? 1.0 : -1.0;
  // in the thigh's frame (after its rotation about y): the knee, then the foot below the rotated calf
  const double knee = thigh, foot = thigh + calf;
  const double x = -g.thigh_length * std::sin(knee) - g.calf_length * std::sin(foot);
  const double z = -g.thigh_length * std::cos(knee) - g.calf_length * std::cos(foot);
  // the thigh's offset from the hip, then the hip's abduction about x
  const double y = left * g.thigh_y;
  const double c = std::cos(hip), s = std::sin(hip);
  return {front * g.hip_x + x, left * g.hip_y + c * y - s * z, s * y + c * z};
}

std::array<double, 3 * kNumFeet> feet_in_body(const LegGeometry& g, const std::array<double, kNumJoints>& q) {
  std::array<double, 3 * kNumFeet> out{};
  for (int leg = 0; leg < kNumFeet; ++leg) {
    const Vec3 f = foot_in_body(g, leg, q[3 * leg], q[3 * leg + 1], q[3 * leg + 2]);
    for (int a = 0; a < 3; ++a) out[3 * leg + a] = f[a];
  }
  return out;
}

Vec3 euler_xyz_of_quaternion(double w, double x, double y, double z) {
  const double roll = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  const double pitch = std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0));
  const double yaw = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  return {roll, pitch, yaw};
}

}  // namespace hipan
