#include "hipan/tasks/locomotion_rewards.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hipan {
namespace {

TEST(LocomotionRewards, TrackingKernelsMatchHandValues) {
  // r1: ||(0.5, 0) - (0.3, 0.1)|| = sqrt(0.05) = 0.2236; exp(-0.2236 / 0.25) = 0.4088
  EXPECT_NEAR(reward_velocity_tracking(0.5, 0.0, 0.3, 0.1), std::exp(-std::sqrt(0.05) / 0.25), 1e-12);
  EXPECT_NEAR(reward_velocity_tracking(0.5, 0.0, 0.3, 0.1), 0.40876, 1e-4);
  EXPECT_DOUBLE_EQ(reward_velocity_tracking(1, -1, 1, -1), 1.0);
  // r2: |1 - 0.5| / 0.25 = 2 -> e^-2
  EXPECT_NEAR(reward_yaw_rate_tracking(1.0, 0.5), std::exp(-2.0), 1e-12);
  // r3: 5 mm off with a 2.5 mm kernel -> e^-2
  EXPECT_NEAR(reward_height_tracking(0.30, 0.295), std::exp(-2.0), 1e-9);
  // r4: 0.1 rad off with 0.05 -> e^-2, symmetric
  EXPECT_NEAR(reward_roll_tracking(0.2, 0.1), std::exp(-2.0), 1e-12);
  EXPECT_NEAR(reward_roll_tracking(0.1, 0.2), std::exp(-2.0), 1e-12);
  // the squared kernels: 5 cm off with sigma 0.0025 -> e^-1; 0.1 rad with 0.05 -> e^-0.2
  EXPECT_NEAR(reward_height_tracking(0.30, 0.25, 0.0025, true), std::exp(-1.0), 1e-9);
  EXPECT_NEAR(reward_roll_tracking(0.2, 0.1, 0.05, true), std::exp(-0.2), 1e-9);
  // squared_tracking_kernels: ||.||^2 = 0.05 -> e^-0.2; 0.5 rad/s off -> e^-1
  EXPECT_NEAR(reward_velocity_tracking(0.5, 0.0, 0.3, 0.1, 0.25, true), std::exp(-0.2), 1e-12);
  EXPECT_NEAR(reward_yaw_rate_tracking(1.0, 0.5, 0.25, true), std::exp(-1.0), 1e-12);
}

TEST(LocomotionRewards, RegularisersMatchHandValues) {
  JointVec a{}, a1{}, a2{};
  a[0] = 1.0, a1[0] = 0.5, a2[0] = 0.5;
  a[3] = -0.2;
  EXPECT_NEAR(reward_action_rate(a, a1), 0.25 + 0.04, 1e-12);
  // a - 2 a1 + a2 = 1 - 1 + 0.5 = 0.5 on joint 0, -0.2 on joint 3
  EXPECT_NEAR(reward_smooth_action(a, a1, a2), 0.25 + 0.04, 1e-12);
  EXPECT_DOUBLE_EQ(reward_body_orientation(-0.3), 0.3);
  EXPECT_NEAR(reward_body_velocity(0.5, 1.0, 2.0, -0.2, -1e-3), -0.2 * 0.25 - 1e-3 * 5.0, 1e-12);
  JointVec qd{}, qd0{};
  qd[1] = 2.0, qd0[1] = 1.0;
  // w10 * 4 + w11 * ((2 - 1) / 0.02)^2 = -4e-4 - 2e-7 * 2500
  EXPECT_NEAR(reward_smooth_joint(qd, qd0, 0.02, -1e-4, -2e-7), -4e-4 - 5e-4, 1e-12);
  JointVec tau{};
  tau[2] = 3.0, tau[7] = -4.0;
  EXPECT_DOUBLE_EQ(reward_torque(tau), 25.0);
  EXPECT_DOUBLE_EQ(reward_indicator(true), 1.0);
  EXPECT_DOUBLE_EQ(reward_indicator(false), 0.0);
}

TEST(LocomotionRewards, WeightedSumScalesByDtAndPenaltyCurriculum) {
  LocoStep s;
  s.cmd = {0.5, 0, 0, 0.3, 0};
  s.v_body = {0.5, 0, 0};
  s.height = 0.3;
  s.collision = true;
  LocoRewardConfig c = LocoRewardConfig::paper();
  c.only_positive = false;
  // perfect tracking: 0.4 + 0.2 + 0.2 + 0.2 = 1; collision -10; times dt 0.02
  const LocoReward full = locomotion_reward(s, c, 1.0);
  EXPECT_NEAR(full.terms[0], 0.4 * 0.02, 1e-12);
  EXPECT_NEAR(full.terms[11], -10 * 0.02, 1e-12);
  EXPECT_NEAR(full.total, (1.0 - 10.0) * 0.02, 1e-12);
  // penalties at k = 0.1: tracking unchanged, collision a tenth
  const LocoReward soft = locomotion_reward(s, c, 0.1);
  EXPECT_NEAR(soft.terms[0], full.terms[0], 1e-15);
  EXPECT_NEAR(soft.terms[11], -1.0 * 0.02, 1e-12);
  c.only_positive = true;
  EXPECT_DOUBLE_EQ(locomotion_reward(s, c, 1.0).total, 0.0);
  c.scale_by_dt = false;
  c.only_positive = false;
  EXPECT_NEAR(locomotion_reward(s, c, 1.0).total, -9.0, 1e-12);
}

TEST(LocomotionRewards, PenaltyCurriculumRisesToOne) {
  LocoRewardConfig c = LocoRewardConfig::paper();
  EXPECT_NEAR(penalty_scale(c, 0), 0.05, 1e-12);
  // k <- k^0.997 per 24 steps: after 24 steps 0.05^0.997
  EXPECT_NEAR(penalty_scale(c, 24), std::pow(0.05, 0.997), 1e-12);
  EXPECT_GT(penalty_scale(c, 24 * 2000), 0.99);
  EXPECT_LT(penalty_scale(c, 24 * 100), penalty_scale(c, 24 * 200));
}

TEST(LocomotionRewards, FeetAirTimeRewardsLongStepsAtTouchdownWhileCommandedToMove) {
  const std::array<double, kNumFeet> air{0.6, 0.3, 0.9, 0.2};
  const std::array<uint8_t, kNumFeet> down{1, 1, 0, 0};
  // feet 0 and 1 touch down: (0.6 - 0.5) + (0.3 - 0.5) = -0.1; the airborne ones do not count
  EXPECT_NEAR(reward_feet_air_time(air, down, 0.5, 0.0), -0.1, 1e-12);
  EXPECT_NEAR(reward_feet_air_time(air, {1, 0, 1, 0}, 0.0, -0.3), 0.5, 1e-12);
  EXPECT_EQ(reward_feet_air_time(air, down, 0.05, 0.05), 0.0);  // standing commands: no step reward
  // the thresholds come from the config (issue #23: numbers out of code)
  EXPECT_NEAR(reward_feet_air_time(air, down, 0.5, 0.0, 0.25, 0.1), 0.4, 1e-12);
  EXPECT_EQ(reward_feet_air_time(air, down, 0.5, 0.0, 0.5, 0.6), 0.0);
  const LocoRewardConfig read =
      LocoRewardConfig::from_config(ConfigReader::parse("air_time_target: 0.25\nair_time_min_command: 0.6\n", "r.yaml"));
  EXPECT_EQ(read.air_time_target, 0.25);
  EXPECT_EQ(read.air_time_min_command, 0.6);
  EXPECT_EQ(LocoRewardConfig{}.air_time_target, 0.5);
  // it is a task term: off by default (the table has none) and not scaled by the penalty curriculum
  LocoStep s;
  s.cmd = {0.5, 0, 0, 0.28, 0};
  s.air_time = air;
  s.touchdown = {0, 0, 1, 0};
  LocoRewardConfig c = LocoRewardConfig::paper();
  c.only_positive = false;
  EXPECT_EQ(locomotion_reward(s, c, 0.1).terms[12], 0.0);
  c.weights[12] = 0.4;
  EXPECT_NEAR(locomotion_reward(s, c, 0.1).terms[12], 0.4 * 0.4 * 0.02, 1e-12);
  EXPECT_FALSE(is_penalty_term(12));
  EXPECT_TRUE(is_penalty_term(11));
}

}  // namespace
}  // namespace hipan
