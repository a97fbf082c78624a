// the one writer of the high level's input (SPEC §5): the teacher's state
// s = (x_M, o_p^H, x_m, p_gs^B) and the student's observation o = (o_D, o_p^H,
// x_m_hat, p_g^B), from what the robot knows of itself (TierState: a tier's
// state in simulation, odometry and the imu on a robot), the previous command
// and the goal. training (tasks/navigation), both HiPAN navigators and a robot
// node all write through here, so what trains is what runs.
#pragma once

#include <array>

#include "hipan/core/math.h"
#include "hipan/core/obs_layout.h"
#include "hipan/robot/obs_layout.h"

namespace hipan {

/// The body's state in the terms every tier (and a robot) can give.
struct TierState {
  double x{0}, y{0}, z{0.30}, yaw{0};  // world: base position and heading
  double vx{0}, vy{0}, vz{0};          // achieved linear velocity, body frame
  double wx{0}, wy{0}, wz{0};          // achieved angular velocity, body frame
  double height{0.30};                 // base above the ground under it
  double roll{0}, pitch{0};            // world roll and pitch
};

/// x_m (motion_state_layout: vx, vy, vz in the body frame, h, roll) of a state: the true motion
/// state, the teacher's.
std::array<double, 5> true_motion_state(const TierState& s);

/// c_{t-1} at an episode's first step: standing still in the posture the robot is in.
Command stand_command(const TierState& s);

/// A goal in the world (z: the ground under it) relative to the base, in the body frame: x and y
/// rotated into the base's heading, z the goal's less the base's.
Vec3 goal_in_body(const TierState& s, const Vec3& goal);

/// What the high level's input is written from.
struct HighLevelInput {
  TierState state;                  // the imu's roll, pitch and body rates (the pose is not read)
  Command previous{};               // c_{t-1}
  Vec3 goal_body{Vec3::Zero()};     // the goal (the teacher's next sub-goal): goal_in_body
  std::array<double, 5> motion{};   // x_m: the true motion state (teacher) or the estimate x_m_hat (student)
};

/// Where the non-perception blocks lie in a high-level layout (navigation_teacher_layout or a
/// navigation_student_layout): o_p^H, x_m and the goal ("subgoal_body" or "goal_body").
struct HighLevelSlices {
  int roll_pitch{0}, angular{0}, previous{0}, velocity{0}, height{0}, roll{0}, goal{0};
  int depth{0}, depth_size{0};  // the student's depth image (size 0 in the teacher's layout)
  HighLevelSlices() = default;
  explicit HighLevelSlices(const ObsLayout& layout);
};

/// Writes o_p^H, x_m and the goal in the body frame into `out` (the layout's full vector) at
/// `slices`: roll and pitch, the body rates, c_{t-1}, x_m, and the goal, its z the ground under it
/// less the ground under the base (goal_body's z plus x_m's h).
void write_high_level_state(const HighLevelSlices& slices, const HighLevelInput& in, float* out);

/// The teacher's state s (navigation_teacher_layout): the local maps M_3D and M_2.5D (sense/
/// crop_local_maps), then write_high_level_state with the true x_m.
void write_teacher_state(const HighLevelInput& in, const float* map3d, const float* map25d, float* out);
/// The same into either teacher layout (navigation_teacher_layout(visits)): with the visits channel
/// (sense/VisitCounts::crop) after M_2.5D when `visits25d` is given, which the layout must then have.
void write_teacher_state(const HighLevelInput& in, const float* map3d, const float* map25d, const float* visits25d,
                         float* out);

/// The student's observation o (`slices` of a navigation_student_layout): the depth image, already
/// clipped, normalised and resized to the layout's (sense/preprocess_depth), then
/// write_high_level_state with x_m_hat.
void write_student_obs(const HighLevelSlices& slices, const HighLevelInput& in, const float* depth, float* out);

}  // namespace hipan
