// the go1's observation blocks (SPEC §4), defined once. environments fill
// them, policies read them, exports carry them.
#pragma once

#include <array>

#include "hipan/core/config.h"
#include "hipan/core/obs_layout.h"

namespace hipan {

/// The command interface c = [vx, vy, wz, h, roll] and its ranges (SPEC §3), defined once: the
/// size of every command array, the low level's and the high level's.
inline constexpr int kNumCommands = 5;
using Command = std::array<double, kNumCommands>;  // vx, vy, wz (body frame), h, roll (world)
inline constexpr std::array<std::array<double, 2>, kNumCommands> kCommandRanges{
    {{-1.5, 1.5}, {-1.0, 1.0}, {-1.5, 1.5}, {0.1, 0.4}, {-1.0, 1.0}}};

/// o_p (57): q, qdot, feet in the body frame, contacts, roll and pitch, body angular velocity,
/// previous action.
const ObsLayout& proprioception_layout();
/// x_m (5): body linear velocity (body frame), body height above the ground, world roll.
const ObsLayout& motion_state_layout();
/// The randomised parameters in x_d (18): payload, com offset, friction, restitution, torque scale.
const ObsLayout& domain_parameters_layout();

using CommandRanges = std::array<std::array<double, 2>, kNumCommands>;

/// A high-level policy's action mapping: c = centre + half_width * a, per channel. A run may train
/// on other ranges than SPEC §3's (NavigationConfig::command_ranges); its policy file carries the
/// mapping it trained with ("navigation" metadata: action.centre, action.half_width), and the
/// navigators read it from there.
struct CommandMap {
  Command centre{}, half_width{};
  /// The mapping onto [lo, hi] per channel.
  static CommandMap of(const CommandRanges& ranges);
  /// SPEC §3's: of(kCommandRanges).
  static const CommandMap& spec();
};

/// `c`'s `command_ranges` mapping (vx, vy, wz, h, roll: each a [lo, hi] range), over `fallback`.
CommandRanges read_command_ranges(const ConfigReader& c, const CommandRanges& fallback = kCommandRanges);

/// The command for a high-level policy's normalised action a (kNumCommands values): per channel
/// centre + half_width * clip(a, -1, 1); `beyond` is set when a channel lies outside [-1, 1] or is
/// not finite (r9's flag, SPEC §5).
Command command_from_action(const float* action, const CommandMap& map, bool* beyond);
/// The same over SPEC §3's ranges.
Command command_from_action(const float* action, bool* beyond);

/// The high level's proprioception o_p^H (10, SPEC Departures 7): roll and pitch (world), the
/// body's angular velocity (body frame), the previous command c_{t-1}.
const ObsLayout& high_level_proprioception_layout();
/// The high-level teacher's state s = (x_M, o_p^H, x_m, p_gs^B) (SPEC §5): M_3D (14 x 11 x 11,
/// x-major), M_2.5D (31 x 21), o_p^H (10), x_m (5), the next sub-goal in the body frame (3).
const ObsLayout& navigation_teacher_layout();
/// The teacher's state with its memory (issue #44, a declared departure): navigation_teacher_layout
/// with a visits channel beside M_2.5D, "visits25d" (31 x 21, sense/VisitCounts::crop) right after
/// "map25d", so that the spatial encoder reads M_2.5D as two channels.
const ObsLayout& navigation_teacher_visits_layout();
/// One of the two by whether it has the visits channel.
const ObsLayout& navigation_teacher_layout(bool visits);
/// The high-level student's observation o = (o_D, o_p^H, x_m_hat, p_g^B) (SPEC §5): the normalised
/// depth image (height x width, row-major), then the teacher's o_p^H and x_m slices, then the
/// final goal in the body frame (goal_body): the non-map part in the teacher's order.
ObsLayout navigation_student_layout(int depth_height, int depth_width);

}  // namespace hipan
