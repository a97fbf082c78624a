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

namespace {
// a teacher layout's slices, looked up once (this runs every step of every training robot)
struct TeacherSlices {
  explicit TeacherSlices(const ObsLayout& l)
      : high(l), map3d(l.at("map3d")), map25d(l.at("map25d")), visits(l.has("visits25d") ? l.at("visits25d") : ObsSlice{}) {}
  HighLevelSlices high;
  ObsSlice map3d, map25d, visits;
};
void copy_into(const float* from, const ObsSlice& slice, float* out) {
  if (from != out + slice.offset) std::copy(from, from + slice.size, out + slice.offset);
}
}  // namespace

void write_teacher_state(const HighLevelInput& in, const float* map3d, const float* map25d, const float* visits25d,
                         float* out) {
  static const TeacherSlices plain(navigation_teacher_layout()), with_visits(navigation_teacher_visits_layout());
  const TeacherSlices& sl = visits25d ? with_visits : plain;
  copy_into(map3d, sl.map3d, out);
  copy_into(map25d, sl.map25d, out);
  if (visits25d) copy_into(visits25d, sl.visits, out);
  write_high_level_state(sl.high, in, out);
}

void write_teacher_state(const HighLevelInput& in, const float* map3d, const float* map25d, float* out) {
  write_teacher_state(in, map3d, map25d, nullptr, out);
}

void write_student_obs(const HighLevelSlices& slices, const HighLevelInput& in, const float* depth, float* out) {
  require(slices.depth_size > 0, "write_student_obs", "a layout with a depth slice (navigation_student_layout)");
  if (depth != out + slices.depth) std::copy(depth, depth + slices.depth_size, out + slices.depth);
  write_high_level_state(slices, in, out);
}

}  // namespace hipan
