#include "hipan/plan/path.h"

#include <gtest/gtest.h>

namespace hipan {

TEST(Path, ResampleSpacesPointsAndEndsAtTheGoal) {
  const std::vector<Vec2> pts = {{0, 0}, {3, 0}, {3, 2.5}};
  const auto sub = resample_path(pts, 1.0);
  ASSERT_EQ(sub.size(), 6u);  // at 1, 2, 3, 4, 5 m and the end (5.5 m)
  EXPECT_NEAR((sub[0] - Vec2(1, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((sub[2] - Vec2(3, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((sub[3] - Vec2(3, 1)).norm(), 0, 1e-12);
  EXPECT_NEAR((sub.back() - Vec2(3, 2.5)).norm(), 0, 1e-12);
  // a spacing longer than the path leaves only the goal (the curriculum's last level)
  const auto last = resample_path(pts, 10.0);
  ASSERT_EQ(last.size(), 1u);
  EXPECT_EQ(last[0], Vec2(3, 2.5));
  EXPECT_NEAR(PlannedPath::polyline_length(pts), 5.5, 1e-12);
}

TEST(Path, ExactMultipleDoesNotRepeatTheEnd) {
  const auto sub = resample_path({{0, 0}, {2, 0}}, 1.0);
  ASSERT_EQ(sub.size(), 2u);
  EXPECT_EQ(sub.back(), Vec2(2, 0));
}

}  // namespace hipan
