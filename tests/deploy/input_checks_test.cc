// the robot node's input checks (issue #48): each kind of bad input refused with its reason.
#include "hipan/deploy/input_checks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace hipan {
namespace {

// an image of w x h pixels of type T (uint16_t: 16UC1, float: 32FC1), rows unpadded
template <class T>
DepthImage image(const std::vector<T>& px, uint32_t w, uint32_t h) {
  DepthImage im;
  im.encoding = sizeof(T) == 2 ? "16UC1" : "32FC1", im.width = w, im.height = h;
  im.step = static_cast<uint32_t>(sizeof(T)) * w;
  im.data.resize(px.size() * sizeof(T));
  std::memcpy(im.data.data(), px.data(), im.data.size());
  return im;
}

DepthImage image_u16(const std::vector<uint16_t>& px, uint32_t w, uint32_t h) { return image(px, w, h); }
DepthImage image_f32(const std::vector<float>& px, uint32_t w, uint32_t h) { return image(px, w, h); }

bool refused_with(const InputCheck& c, const std::string& words) {
  return !c.ok && c.reason.find(words) != std::string::npos;
}

TEST(InputChecks, DepthInMillimetresOrMetresBecomesMetres) {
  std::vector<float> m;
  ASSERT_TRUE(depth_to_metres(image_u16({1500, 0, 4000, 250}, 2, 2), 0.001, m).ok);
  EXPECT_FLOAT_EQ(m[0], 1.5f);
  EXPECT_FLOAT_EQ(m[1], 0.0f);  // no return
  EXPECT_FLOAT_EQ(m[3], 0.25f);
  ASSERT_TRUE(depth_to_metres(image_f32({2.0f, std::nanf(""), INFINITY, -1.0f}, 2, 2), 0.001, m).ok);
  EXPECT_EQ(m, (std::vector<float>{2.0f, 0, 0, 0}));
  // a padded row (step beyond the pixels) reads the pixels only
  DepthImage padded = image_u16({1000, 2000, 7, 3000, 4000, 7}, 2, 2);
  padded.step = 6;
  ASSERT_TRUE(depth_to_metres(padded, 0.001, m).ok);
  EXPECT_EQ(m, (std::vector<float>{1.0f, 2.0f, 3.0f, 4.0f}));
}

TEST(InputChecks, BadDepthIsRefusedWithItsReason) {
  std::vector<float> m;
  EXPECT_TRUE(refused_with(depth_to_metres(image_u16({0, 0, 0, 0}, 2, 2), 0.001, m), "no valid pixel"));
  EXPECT_TRUE(refused_with(depth_to_metres(image_f32(std::vector<float>(4, std::nanf("")), 2, 2), 0.001, m),
                           "no valid pixel"));
  DepthImage rgb = image_u16({1, 2, 3, 4}, 2, 2);
  rgb.encoding = "rgb8";
  EXPECT_TRUE(refused_with(depth_to_metres(rgb, 0.001, m), "encoding 'rgb8'"));
  DepthImage short_image = image_u16({1, 2, 3, 4}, 2, 2);
  short_image.height = 3;  // claims a row more than it holds
  EXPECT_TRUE(refused_with(depth_to_metres(short_image, 0.001, m), "holds 8 B"));
  DepthImage narrow = image_u16({1, 2, 3, 4}, 2, 2);
  narrow.step = 3;
  EXPECT_TRUE(refused_with(depth_to_metres(narrow, 0.001, m), "step 3 B"));
  DepthImage big = image_u16({1, 2, 3, 4}, 2, 2);
  big.big_endian = true;
  EXPECT_TRUE(refused_with(depth_to_metres(big, 0.001, m), "big-endian"));
  EXPECT_TRUE(refused_with(depth_to_metres(image_u16({}, 0, 0), 0.001, m), "0 x 0"));
}

TEST(InputChecks, StampsOutOfOrderOrRepeatedAreRefused) {
  StampOrder order;
  EXPECT_TRUE(order.accept(10.0).ok);
  EXPECT_TRUE(order.accept(10.1).ok);
  EXPECT_TRUE(refused_with(order.accept(10.05), "out of order"));
  EXPECT_TRUE(refused_with(order.accept(10.1), "out of order"));
  EXPECT_TRUE(refused_with(order.accept(std::nan("")), "not finite"));
  EXPECT_TRUE(order.accept(10.2).ok);
  EXPECT_DOUBLE_EQ(order.last(), 10.2);
}

TEST(InputChecks, AGoalMustBeFiniteAndWithinReach) {
  EXPECT_TRUE(check_goal({10, 5}, {0, 0}, 30).ok);
  EXPECT_TRUE(refused_with(check_goal({std::nan(""), 0}, {0, 0}, 30), "not finite"));
  EXPECT_TRUE(refused_with(check_goal({40, 0}, {0, 0}, 30), "unreachable: 40.0 m away"));
}

TEST(InputChecks, JointStatesAreMatchedByNameAndBadOnesRefused) {
  const RobotSpec& go1 = RobotSpec::go1();
  // the driver's order reversed: matched back by name
  std::vector<std::string> names(go1.joint_names.rbegin(), go1.joint_names.rend());
  std::vector<double> pos, vel;
  for (int i = 0; i < kNumJoints; ++i) pos.push_back(0.1 * (kNumJoints - 1 - i)), vel.push_back(-i);
  std::array<double, kNumJoints> q{}, qd{};
  ASSERT_TRUE(joints_from_state(names, pos, vel, go1, q, qd).ok);
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_DOUBLE_EQ(q[j], 0.1 * j);
    EXPECT_DOUBLE_EQ(qd[j], -(kNumJoints - 1 - j));
  }
  auto fewer = names;
  fewer.pop_back();
  EXPECT_TRUE(refused_with(joints_from_state(fewer, pos, vel, go1, q, qd), "11 names"));
  auto unknown = names;
  unknown[3] = "FL_knee";
  EXPECT_TRUE(refused_with(joints_from_state(unknown, pos, vel, go1, q, qd), "'FL_knee': not a Go1 joint"));
  auto twice = names;
  twice[1] = twice[0];
  EXPECT_TRUE(refused_with(joints_from_state(twice, pos, vel, go1, q, qd), "twice"));
  EXPECT_TRUE(refused_with(joints_from_state(names, pos, {}, go1, q, qd), "0 velocities"));
  auto nan = pos;
  nan[5] = std::nan("");
  EXPECT_TRUE(refused_with(joints_from_state(names, nan, vel, go1, q, qd), "not finite"));
}

}  // namespace
}  // namespace hipan
