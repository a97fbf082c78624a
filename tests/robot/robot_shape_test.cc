#include "hipan/robot/robot_shape.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hipan {

TEST(RobotShape, UnrolledSectionIsTheTrunkBox) {
  const RobotShape s;
  const auto& c = s.config();
  EXPECT_NEAR(s.top_offset(0.0, 0.0), c.half_thickness, 1e-12);
  EXPECT_NEAR(s.top_offset(c.half_width, 0.0), c.half_thickness, 1e-12);
  EXPECT_TRUE(std::isinf(s.top_offset(c.half_width + 0.01, 0.0)));
  EXPECT_NEAR(s.top_height(s.nominal()), c.nominal_height + c.half_thickness, 1e-12);
  const auto ext = s.lateral_extent(0.0);
  EXPECT_NEAR(ext[0], -c.half_width, 1e-12);
  EXPECT_NEAR(ext[1], c.half_width, 1e-12);
}

TEST(RobotShape, RollLowersOneSideAndRaisesTheOther) {
  const RobotShape s;
  const double roll = 0.5;  // positive roll raises the left (+y) side
  EXPECT_GT(s.top_offset(0.1, roll), s.top_offset(0.0, roll));
  EXPECT_LT(s.top_offset(-0.1, roll), s.top_offset(0.0, roll));
  // the envelope of the rotated rectangle, against its corner formula
  const double c = std::cos(roll), sn = std::sin(roll);
  const double w = s.config().half_width, t = s.config().half_thickness;
  const double left_top_y = w * c - t * sn, left_top_z = w * sn + t * c;
  EXPECT_NEAR(s.top_offset(left_top_y, roll), left_top_z, 1e-9);
  // the rolled body is narrower than it is wide
  const auto ext = s.lateral_extent(roll);
  EXPECT_NEAR(ext[1], w * c + t * sn, 1e-9);
  EXPECT_NEAR(s.max_top_offset(-1, 1, roll), left_top_z, 1e-9);
}

TEST(RobotShape, ReachablePosturesFollowTheCommandRanges) {
  const RobotShape s;
  EXPECT_TRUE(s.reachable({0.10, 0.0}));
  EXPECT_TRUE(s.reachable({0.40, 0.0}));
  EXPECT_FALSE(s.reachable({0.09, 0.0}));
  EXPECT_FALSE(s.reachable({0.41, 0.0}));
  EXPECT_FALSE(s.reachable({0.30, 1.1}));
  // a strongly rolled body cannot crouch as low: its lower side would touch the ground
  EXPECT_FALSE(s.reachable({0.10, 1.0}));
  const auto r = s.height_range(1.0);
  EXPECT_GT(r[0], 0.10);
  EXPECT_LE(r[0], r[1]);
  EXPECT_LT(s.lowest_top(), s.top_height({0.10, 0.0}) + 1e-9);
}

}  // namespace hipan
