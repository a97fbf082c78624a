#include "hipan/robot/robot_spec.h"

#include <gtest/gtest.h>

#include <vector>

#include "hipan/core/error.h"
#include "hipan/robot/obs_layout.h"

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

namespace hipan {

// issue #43: the command ranges are SPEC §3's by default and a run's own when it sets them; the
// mapping a policy trained with is what maps its actions
TEST(CommandMap, MapsActionsOntoTheRangesAndFlagsWhatLiesBeyond) {
  bool beyond = false;
  const float zero[kNumCommands] = {0, 0, 0, 0, 0}, ones[kNumCommands] = {1, -1, 1, -1, 1};
  const Command c0 = command_from_action(zero, &beyond);
  EXPECT_FALSE(beyond);
  EXPECT_DOUBLE_EQ(c0[3], 0.25);  // the middle of h's [0.1, 0.4]
  const Command c1 = command_from_action(ones, &beyond);
  EXPECT_DOUBLE_EQ(c1[0], 1.5);
  EXPECT_DOUBLE_EQ(c1[1], -1.0);
  EXPECT_DOUBLE_EQ(c1[3], 0.1);
  const float far[kNumCommands] = {2, 0, 0, 0, 0};
  EXPECT_DOUBLE_EQ(command_from_action(far, &beyond)[0], 1.5);
  EXPECT_TRUE(beyond);
  // a run's own ranges, from its config
  const ConfigReader c = ConfigReader::parse("command_ranges: {vx: [-0.5, 1.0], h: [0.2, 0.3]}\n", "run.yaml");
  const CommandRanges r = read_command_ranges(c);
  EXPECT_EQ(r[0], (std::array<double, 2>{-0.5, 1.0}));
  EXPECT_EQ(r[1], kCommandRanges[1]);
  const CommandMap m = CommandMap::of(r);
  EXPECT_DOUBLE_EQ(command_from_action(ones, m, &beyond)[0], 1.0);
  EXPECT_DOUBLE_EQ(command_from_action(ones, m, &beyond)[3], 0.2);
  const ConfigReader bad = ConfigReader::parse("command_ranges: {wz: [1, 1]}\n", "bad.yaml");
  EXPECT_THROW(read_command_ranges(bad), Error);
}

}  // namespace hipan
