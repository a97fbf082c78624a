#include "hipan/robot/obs_layout.h"

#include <algorithm>
#include <cmath>

namespace hipan {

const ObsLayout& proprioception_layout() {
  static const ObsLayout l = ObsLayout::sequential("o_p", {{"q", 12},
                                                           {"qdot", 12},
                                                           {"feet_body", 12},
                                                           {"contacts", 4},
                                                           {"roll_pitch", 2},
                                                           {"angular_velocity_body", 3},
                                                           {"previous_action", 12}});
  return l;
}

const ObsLayout& motion_state_layout() {
  static const ObsLayout l =
      ObsLayout::sequential("x_m", {{"linear_velocity_body", 3}, {"height", 1}, {"roll", 1}});
  return l;
}

const ObsLayout& domain_parameters_layout() {
  static const ObsLayout l = ObsLayout::sequential(
      "x_d_params", {{"payload", 1}, {"com_offset", 3}, {"friction", 1}, {"restitution", 1}, {"torque_scale", 12}});
  return l;
}

CommandMap CommandMap::of(const CommandRanges& ranges) {
  CommandMap m;
  for (int k = 0; k < kNumCommands; ++k) {
    m.centre[k] = 0.5 * (ranges[k][0] + ranges[k][1]);
    m.half_width[k] = 0.5 * (ranges[k][1] - ranges[k][0]);
  }
  return m;
}

const CommandMap& CommandMap::spec() {
  static const CommandMap m = of(kCommandRanges);
  return m;
}

CommandRanges read_command_ranges(const ConfigReader& c, const CommandRanges& fallback) {
  static const std::array<const char*, kNumCommands> names{"vx", "vy", "wz", "h", "roll"};
  CommandRanges r = fallback;
  const ConfigReader section = c.child("command_ranges");
  for (int k = 0; k < kNumCommands; ++k) {
    r[k] = section.get_range(names[k], r[k]);
    if (!(r[k][1] > r[k][0])) section.fail(names[k], "a range [lo, hi] with lo < hi");
  }
  return r;
}

Command command_from_action(const float* action, const CommandMap& map, bool* beyond) {
  Command c{};
  *beyond = false;
  for (int k = 0; k < kNumCommands; ++k) {
    double a = action[k];
    if (!std::isfinite(a)) a = 0, *beyond = true;
    if (std::abs(a) > 1.0) *beyond = true;
    a = std::clamp(a, -1.0, 1.0);
    c[k] = map.centre[k] + map.half_width[k] * a;
  }
  return c;
}

Command command_from_action(const float* action, bool* beyond) {
  return command_from_action(action, CommandMap::spec(), beyond);
}

const ObsLayout& high_level_proprioception_layout() {
  static const ObsLayout l = ObsLayout::sequential(
      "o_p_high", {{"roll_pitch", 2}, {"angular_velocity_body", 3}, {"previous_command", kNumCommands}});
  return l;
}

namespace {
// the high level's state after its perception: o_p^H, x_m and the goal (`goal` names it: the
// teacher's next sub-goal, the student's final goal), preceded by `perception`
ObsLayout high_level_layout(std::string name, std::vector<std::pair<std::string, int>> perception,
                            const std::string& goal) {
  for (const auto& part : std::vector<std::pair<std::string, int>>{{"roll_pitch", 2},
                                                                   {"angular_velocity_body", 3},
                                                                   {"previous_command", kNumCommands},
                                                                   {"linear_velocity_body", 3},
                                                                   {"height", 1},
                                                                   {"roll", 1},
                                                                   {goal, 3}}) {
    perception.push_back(part);
  }
  return ObsLayout::sequential(std::move(name), perception);
}
}  // namespace

const ObsLayout& navigation_teacher_layout() {
  static const ObsLayout l =
      high_level_layout("s_high_teacher", {{"map3d", 14 * 11 * 11}, {"map25d", 31 * 21}}, "subgoal_body");
  return l;
}

const ObsLayout& navigation_teacher_visits_layout() {
  static const ObsLayout l = high_level_layout(
      "s_high_teacher_visits", {{"map3d", 14 * 11 * 11}, {"map25d", 31 * 21}, {"visits25d", 31 * 21}}, "subgoal_body");
  return l;
}

const ObsLayout& navigation_teacher_layout(bool visits) {
  return visits ? navigation_teacher_visits_layout() : navigation_teacher_layout();
}

ObsLayout navigation_student_layout(int depth_height, int depth_width) {
  return high_level_layout("o_high_student", {{"depth", depth_height * depth_width}}, "goal_body");
}

}  // namespace hipan

