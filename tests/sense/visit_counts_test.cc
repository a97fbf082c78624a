#include "hipan/sense/visit_counts.h"

#include "hipan/core/error.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hipan {
namespace {

TEST(VisitCounts, CountsPerCellClampAtTheBorderAndClear) {
  VisitCounts v({4.0, 3.0}, 0.5);
  EXPECT_EQ(v.add(1.1, 1.2), 1);
  EXPECT_EQ(v.add(1.4, 1.0), 2);   // the same 0.5 m cell: [1, 1.5) x [1, 1.5)
  EXPECT_EQ(v.add(1.6, 1.0), 1);   // the next one in x
  EXPECT_EQ(v.at(1.01, 1.49), 2);
  EXPECT_EQ(v.add(-3.0, 9.0), 1);  // outside: the nearest border cell, (0, 2.5)
  EXPECT_EQ(v.at(0.2, 2.9), 1);
  v.clear();
  EXPECT_EQ(v.at(1.1, 1.2), 0);
  EXPECT_EQ(v.at(0.2, 2.9), 0);
  EXPECT_THROW(VisitCounts({0, 3}, 0.5), Error);
}

TEST(VisitCounts, TheChannelIsTheCountSeenFromTheRobotAtM25DsCells) {
  EXPECT_EQ(visit_channel_value(0), 0.0f);
  EXPECT_NEAR(visit_channel_value(1), 1 - 1 / std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(visit_channel_value(8), 1 - 1 / 3.0, 1e-6);
  EXPECT_LT(visit_channel_value(1000), 1.0f);
  const LocalMapsConfig c;
  VisitCounts v({10.0, 10.0}, 0.5);
  for (int k = 0; k < 8; ++k) v.add(6.2, 5.2);  // 8 visits of the cell [6, 6.5) x [5, 5.5)
  // the robot at (5.2, 5.2) facing +x: the cell lies 0.8-1.3 m ahead, 0-0.3 m to its left
  std::vector<float> out(c.map25d_size());
  v.crop(c, {5.2, 5.2, 0.0}, out.data());
  auto at = [&](double lx, double ly) {
    const int ix = static_cast<int>(std::lround((lx - c.map25d_x.start) / c.map25d_x.step));
    const int iy = static_cast<int>(std::lround((ly - c.map25d_y.start) / c.map25d_y.step));
    return out[ix * c.map25d_y.n + iy];
  };
  EXPECT_NEAR(at(1.0, 0.0), visit_channel_value(8), 1e-6);
  EXPECT_NEAR(at(1.2, 0.2), visit_channel_value(8), 1e-6);
  EXPECT_EQ(at(0.0, 0.0), 0.0f);
  EXPECT_EQ(at(1.0, -0.3), 0.0f);  // the cell to the right, y < 5
  // turned to face +y (yaw pi/2) from (6.2, 4.2): the cell lies ahead again, its x to the robot's right
  v.crop(c, {6.1, 4.2, kPi / 2}, out.data());
  EXPECT_NEAR(at(1.0, 0.0), visit_channel_value(8), 1e-6);
  EXPECT_NEAR(at(1.0, -0.3), visit_channel_value(8), 1e-6);  // x 6.4
  EXPECT_EQ(at(1.0, 0.2), 0.0f);                             // x 5.9
  // beyond the world's edge the channel reads 0, not the border cell's count
  for (int k = 0; k < 5; ++k) v.add(0.1, 0.1);
  v.crop(c, {0.3, 0.3, kPi}, out.data());
  EXPECT_NEAR(at(0.0, 0.0), visit_channel_value(5), 1e-6);
  EXPECT_EQ(at(1.0, 0.0), 0.0f);  // x = -0.7
}

}  // namespace
}  // namespace hipan
