#include "hipan/sense/preprocess.h"

#include <gtest/gtest.h>

#include "../test_worlds.h"
#include "hipan/sense/depth_renderer.h"

namespace hipan {

TEST(Preprocess, SimulatorImagesPassUnchanged) {
  // one code path: the rendered metres through preprocessing equal clip-and-normalise
  const World w = testing::random_world(2, {8, 8}, 30);
  const CameraConfig cam;
  const DepthRenderer r(w, cam);
  BasePose b;
  b.position = {4, 4, 0.3};
  b.yaw = 0.7;
  std::vector<float> metres(r.pixels()), image;
  r.render(camera_pose(cam, b), metres.data());
  const PreprocessConfig c;
  preprocess_depth(c, metres.data(), cam.width, cam.height, image);
  ASSERT_EQ(image.size(), metres.size());
  for (size_t i = 0; i < image.size(); ++i) ASSERT_EQ(image[i], metres[i] / 4.0f);
}

TEST(Preprocess, HolesFillFromTheNearestOrFarthestNeighbour) {
  // a 5 x 3 image: a hole between a near (1 m) and a far (3 m) column
  std::vector<float> base = {1, 0, 3, 3, 3,  //
                             1, 0, 3, 3, 3,  //
                             1, 0, 3, 3, 3};
  auto near = base, far = base;
  fill_holes(HoleFill::kNearest, 5, 3, 8, near);
  fill_holes(HoleFill::kFarthest, 5, 3, 8, far);
  for (int y = 0; y < 3; ++y) {
    EXPECT_EQ(near[y * 5 + 1], 1.0f);
    EXPECT_EQ(far[y * 5 + 1], 3.0f);
  }
  // a wide hole fills pass by pass
  std::vector<float> wide(20 * 4, 0.0f);
  for (int y = 0; y < 4; ++y) wide[y * 20] = 2.0f;
  fill_holes(HoleFill::kNearest, 20, 4, 64, wide);
  for (float v : wide) EXPECT_EQ(v, 2.0f);
}

TEST(Preprocess, RealsenseMillimetresAreClippedNormalisedFilledAndResized) {
  PreprocessConfig c;
  c.out_width = 4;
  c.out_height = 2;
  // 8 x 4 mm image: a hole, a far reading beyond the clip, the rest 2 m
  std::vector<uint16_t> raw(32, 2000);
  raw[9] = 0;
  raw[30] = 6000;
  std::vector<float> out;
  preprocess_depth(c, raw.data(), 8, 4, out);
  ASSERT_EQ(out.size(), 8u);
  for (float v : out) {
    EXPECT_GE(v, 0.5f - 1e-6f);
    EXPECT_LE(v, 1.0f);
  }
  EXPECT_NEAR(out[0], 0.5f, 1e-6);  // the hole was filled with 2 m
  // with no valid pixel at all, everything reads the clip value
  std::vector<uint16_t> empty(32, 0);
  preprocess_depth(c, empty.data(), 8, 4, out);
  for (float v : out) EXPECT_EQ(v, 1.0f);
}

}  // namespace hipan
