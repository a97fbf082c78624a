#include "hipan/robot/robot_spec.h"

#include <algorithm>

namespace hipan {

const RobotSpec& RobotSpec::go1() {
  static const RobotSpec spec = [] {
    RobotSpec s;
    const char* parts[3] = {"hip", "thigh", "calf"};
    for (int l = 0; l < kNumFeet; ++l) {
      const bool left = s.legs[l][1] == 'L', front = s.legs[l][0] == 'F';
      s.foot_geoms[l] = s.legs[l] + "_foot";
      for (int p = 0; p < 3; ++p) {
        const int j = 3 * l + p;
        s.joint_names[j] = s.legs[l] + "_" + parts[p] + "_joint";
      }
      s.q0[3 * l + 0] = left ? 0.1 : -0.1;
      s.q0[3 * l + 1] = front ? 0.8 : 1.0;
      s.q0[3 * l + 2] = -1.5;
      s.q_min[3 * l + 0] = -0.863, s.q_max[3 * l + 0] = 0.863;
      s.q_min[3 * l + 1] = -0.686, s.q_max[3 * l + 1] = 4.501;
      s.q_min[3 * l + 2] = -2.818, s.q_max[3 * l + 2] = -0.888;
      s.torque_limit[3 * l + 0] = 23.7;
      s.torque_limit[3 * l + 1] = 23.7;
      s.torque_limit[3 * l + 2] = 35.55;
    }
    return s;
  }();
  return spec;
}

void RobotSpec::clamp_to_joint_range(float* actions, int n, double margin) const {
  for (int j = 0; j < kNumJoints; ++j) {
    const auto lo = static_cast<float>((q_min[j] + margin - q0[j]) / action_scale);
    const auto hi = static_cast<float>((q_max[j] - margin - q0[j]) / action_scale);
    for (int i = 0; i < n; ++i) {
      float& a = actions[static_cast<size_t>(i) * kNumJoints + j];
      a = std::clamp(a, lo, hi);
    }
  }
}

}  // namespace hipan
