#include "hipan/robot/robot_spec.h"

#include <gtest/gtest.h>

#include <vector>

namespace hipan {

TEST(RobotSpec, ClampKeepsTargetsInsideTheJointRange) {
  const RobotSpec& s = RobotSpec::go1();
  // robot 0 asks for far beyond every limit, robot 1 for far below, robot 2 for the nominal pose
  std::vector<float> a(3 * kNumJoints);
  for (int j = 0; j < kNumJoints; ++j) a[j] = 100.f, a[kNumJoints + j] = -100.f, a[2 * kNumJoints + j] = 0.f;
  s.clamp_to_joint_range(a.data(), 3, 0.1);
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_NEAR(s.q0[j] + s.action_scale * a[j], s.q_max[j] - 0.1, 1e-5) << s.joint_names[j];
    EXPECT_NEAR(s.q0[j] + s.action_scale * a[kNumJoints + j], s.q_min[j] + 0.1, 1e-5) << s.joint_names[j];
    EXPECT_EQ(a[2 * kNumJoints + j], 0.f) << "the nominal pose is inside the range";
  }
  // a crouched calf (-2.2 rad) plus a trot's 1.1 rad fold would be 0.5 rad past its stop at -2.818
  std::vector<float> calf(kNumJoints, 0.f);
  calf[2] = static_cast<float>((-2.2 - 1.1 - s.q0[2]) / s.action_scale);
  s.clamp_to_joint_range(calf.data(), 1, 0.1);
  EXPECT_NEAR(s.q0[2] + s.action_scale * calf[2], -2.718, 1e-5);
}

}  // namespace hipan
