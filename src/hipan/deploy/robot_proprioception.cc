#include "hipan/deploy/robot_proprioception.h"

#include "hipan/robot/obs_layout.h"

namespace hipan {

void write_robot_proprioception(const RobotMeasurement& m, const std::array<double, kNumJoints>& previous_action,
                                float* o_p, const LegGeometry& legs) {
  // o_p's order (proprioception_layout): q, qdot, feet_body, contacts, roll_pitch, angular velocity,
  // previous action
  int k = 0;
  for (double v : m.q) o_p[k++] = static_cast<float>(v);
  for (double v : m.qd) o_p[k++] = static_cast<float>(v);
  for (double v : feet_in_body(legs, m.q)) o_p[k++] = static_cast<float>(v);
  for (double f : m.foot_force) o_p[k++] = f > kContactForce ? 1.0f : 0.0f;
  o_p[k++] = static_cast<float>(m.roll);
  o_p[k++] = static_cast<float>(m.pitch);
  for (double w : m.angular_velocity) o_p[k++] = static_cast<float>(w);
  for (double a : previous_action) o_p[k++] = static_cast<float>(a);
}

}  // namespace hipan
