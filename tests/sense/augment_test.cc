#include "hipan/sense/augment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace hipan {

TEST(Augment, SameSeedSameImage) {
  const AugmentConfig c;
  std::vector<float> a(320 * 180, 0.5f), b = a;
  Rng ra(9, 1), rb(9, 1);
  augment_depth(c, 320, 180, a.data(), ra);
  augment_depth(c, 320, 180, b.data(), rb);
  EXPECT_EQ(a, b);
  std::vector<float> d(320 * 180, 0.5f);
  Rng rd(10, 1);
  augment_depth(c, 320, 180, d.data(), rd);
  EXPECT_NE(a, d);
}

TEST(Augment, NoiseHasTheConfiguredStatistics) {
  AugmentConfig c;
  c.erase_prob = 0;
  c.blur_prob = 0;
  c.noise_std = 0.02;
  std::vector<float> img(320 * 180, 0.5f);
  Rng rng(1);
  augment_depth(c, 320, 180, img.data(), rng);
  double mean = 0, var = 0;
  for (float v : img) mean += v - 0.5;
  mean /= img.size();
  for (float v : img) var += (v - 0.5 - mean) * (v - 0.5 - mean);
  var /= img.size();
  EXPECT_NEAR(mean, 0.0, 0.0005);
  EXPECT_NEAR(std::sqrt(var), 0.02, 0.0005);
}

TEST(Augment, ErasingWritesRectanglesOfTheConfiguredSize) {
  AugmentConfig c;
  c.erase_prob = 1;
  c.erase_max_count = 1;
  c.blur_prob = 0;
  c.noise_std = 0;
  for (uint64_t seed = 0; seed < 50; ++seed) {
    std::vector<float> img(320 * 180, 0.7f);
    Rng rng(seed);
    augment_depth(c, 320, 180, img.data(), rng);
    int erased = 0;
    for (float v : img) erased += v == 0.0f;
    EXPECT_GE(erased, 0.5 * c.erase_area[0] * img.size());
    EXPECT_LE(erased, 1.5 * c.erase_area[1] * img.size());
  }
}

TEST(Augment, BlurKeepsTheMeanAndSmoothsAStep) {
  std::vector<float> img(40 * 10, 0.0f);
  for (int y = 0; y < 10; ++y) for (int x = 20; x < 40; ++x) img[y * 40 + x] = 1.0f;
  gaussian_blur(40, 10, 1.0, img.data());
  EXPECT_NEAR(img[5 * 40 + 19] + img[5 * 40 + 20], 1.0f, 1e-5);
  EXPECT_GT(img[5 * 40 + 19], 0.2f);
  EXPECT_LT(img[5 * 40 + 20], 0.8f);
}

TEST(Augment, CameraJitterStaysInThePapersRanges) {
  const AugmentConfig c;
  Rng rng(4);
  double max_off = 0, max_pitch = 0;
  for (int i = 0; i < 1000; ++i) {
    const CameraJitter j = draw_camera_jitter(c, rng);
    max_off = std::max(max_off, j.offset.cwiseAbs().maxCoeff());
    max_pitch = std::max(max_pitch, std::abs(j.pitch));
  }
  EXPECT_LE(max_off, 0.05);
  EXPECT_GT(max_off, 0.045);
  EXPECT_LE(max_pitch, deg_to_rad(2.5));
  EXPECT_GT(max_pitch, deg_to_rad(2.3));
}

}  // namespace hipan
