#include "hipan/robot/obs_layout.h"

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

}  // namespace hipan
