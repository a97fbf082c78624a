#include "hipan/robot/obs_layout.h"

#include "hipan/core/error.h"

namespace hipan {

const ObsSlice& ObsLayout::at(const std::string& slice) const {
  for (const ObsSlice& s : slices) {
    if (s.name == slice) return s;
  }
  throw Error("observation layout '" + name + "' has no slice '" + slice + "'");
}

ObsLayout ObsLayout::sequential(std::string name, const std::vector<std::pair<std::string, int>>& parts) {
  ObsLayout l;
  l.name = std::move(name);
  int offset = 0;
  for (const auto& [n, size] : parts) {
    l.slices.push_back({n, offset, size});
    offset += size;
  }
  return l;
}

const ObsLayout& ObsLayout::proprioception() {
  static const ObsLayout l = sequential("o_p", {{"q", 12},
                                                {"qdot", 12},
                                                {"feet_body", 12},
                                                {"contacts", 4},
                                                {"roll_pitch", 2},
                                                {"angular_velocity_body", 3},
                                                {"previous_action", 12}});
  return l;
}

const ObsLayout& ObsLayout::motion_state() {
  static const ObsLayout l =
      sequential("x_m", {{"linear_velocity_body", 3}, {"height", 1}, {"roll", 1}});
  return l;
}

const ObsLayout& ObsLayout::domain_parameters() {
  static const ObsLayout l = sequential(
      "x_d_params", {{"payload", 1}, {"com_offset", 3}, {"friction", 1}, {"restitution", 1}, {"torque_scale", 12}});
  return l;
}

}  // namespace hipan
