#include "hipan/deploy/high_level_obs.h"

#include <algorithm>
#include <cmath>

#include "hipan/core/error.h"

namespace hipan {

std::array<double, 5> true_motion_state(const TierState& s) { return {s.vx, s.vy, s.vz, s.height, s.roll}; }

Command stand_command(const TierState& s) { return {0, 0, 0, s.height, s.roll}; }

Vec3 goal_in_body(const TierState& s, const Vec3& goal) {
  const double gx = goal.x() - s.x, gy = goal.y() - s.y;
  const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
  return {c * gx + sn * gy, -sn * gx + c * gy, goal.z() - s.z};
}

HighLevelSlices::HighLevelSlices(const ObsLayout& l) {
  roll_pitch = l.at("roll_pitch").offset, angular = l.at("angular_velocity_body").offset;
  previous = l.at("previous_command").offset, velocity = l.at("linear_velocity_body").offset;
  height = l.at("height").offset, roll = l.at("roll").offset;
  goal = l.has("subgoal_body") ? l.at("subgoal_body").offset : l.at("goal_body").offset;
  if (l.has("depth")) depth = l.at("depth").offset, depth_size = l.at("depth").size;
}

void write_high_level_state(const HighLevelSlices& sl, const HighLevelInput& in, float* out) {
  const TierState& s = in.state;
  // o_p^H: the imu's roll, pitch and body rates, the previous command
  out[sl.roll_pitch] = static_cast<float>(s.roll), out[sl.roll_pitch + 1] = static_cast<float>(s.pitch);
  out[sl.angular] = static_cast<float>(s.wx), out[sl.angular + 1] = static_cast<float>(s.wy);
  out[sl.angular + 2] = static_cast<float>(s.wz);
  for (int k = 0; k < kNumCommands; ++k) out[sl.previous + k] = static_cast<float>(in.previous[k]);
  // x_m (or x_m_hat): vx, vy, vz, h, roll
  const auto& m = in.motion;
  for (int k = 0; k < 3; ++k) out[sl.velocity + k] = static_cast<float>(m[k]);
  out[sl.height] = static_cast<float>(m[3]), out[sl.roll] = static_cast<float>(m[4]);
  // the goal in the body frame; z: the ground under it against the ground here (base z less h)
  out[sl.goal] = static_cast<float>(in.goal_body.x());
  out[sl.goal + 1] = static_cast<float>(in.goal_body.y());
  out[sl.goal + 2] = static_cast<float>(in.goal_body.z() + m[3]);
}

void write_teacher_state(const HighLevelInput& in, const float* map3d, const float* map25d, float* out) {
  // the layout's slices, looked up once (this runs every step of every training robot)
  static const ObsLayout& l = navigation_teacher_layout();
  static const HighLevelSlices slices(l);
  static const ObsSlice m3 = l.at("map3d"), m25 = l.at("map25d");
  if (map3d != out + m3.offset) std::copy(map3d, map3d + m3.size, out + m3.offset);
  if (map25d != out + m25.offset) std::copy(map25d, map25d + m25.size, out + m25.offset);
  write_high_level_state(slices, in, out);
}

void write_student_obs(const HighLevelSlices& slices, const HighLevelInput& in, const float* depth, float* out) {
  require(slices.depth_size > 0, "write_student_obs", "a layout with a depth slice (navigation_student_layout)");
  if (depth != out + slices.depth) std::copy(depth, depth + slices.depth_size, out + slices.depth);
  write_high_level_state(slices, in, out);
}

}  // namespace hipan
