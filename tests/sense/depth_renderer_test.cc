#include "hipan/sense/depth_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "../test_worlds.h"
#include "embree_scene.h"
#include "hipan/world/family.h"

namespace hipan {

namespace {

// analytic z-depth of a pixel's ray against the plane z = 0 and one yawed box
double analytic_depth(const CameraConfig& cam, const CameraPose& pose, int u, int v, const Box* box) {
  const Vec3 d = pose.rotation * pixel_ray(cam, u, v);
  double t = std::numeric_limits<double>::infinity();
  if (d.z() < 0) t = -pose.origin.z() / d.z();
  if (box) {
    // slab test in the box's frame
    const Mat3 r = rotation_xyz(0, 0, box->yaw);
    const Vec3 o = r.transpose() * (pose.origin - box->center), dl = r.transpose() * d;
    double t0 = -1e18, t1 = 1e18;
    for (int k = 0; k < 3; ++k) {
      if (std::abs(dl[k]) < 1e-15) {
        if (std::abs(o[k]) > box->half_extents[k]) t0 = 1e18;
        continue;
      }
      double a = (-box->half_extents[k] - o[k]) / dl[k], b = (box->half_extents[k] - o[k]) / dl[k];
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
    }
    if (t0 <= t1 && t0 > 0) t = std::min(t, t0);
  }
  return std::min(t, cam.clip);
}

std::vector<float> render(const DepthRenderer& r, const CameraPose& pose) {
  std::vector<float> img(r.pixels());
  r.render(pose, img.data());
  return img;
}

}  // namespace

TEST(DepthRenderer, IntrinsicsFollowTheFieldOfView) {
  const CameraConfig c;
  EXPECT_NEAR(c.fx(), 160.0 / std::tan(deg_to_rad(43.5)), 1e-9);
  EXPECT_NEAR(c.fy(), 90.0 / std::tan(deg_to_rad(29.0)), 1e-9);
  const Vec3 r = pixel_ray(c, 0, 0);  // top-left: left (+y) and up (+z)
  EXPECT_GT(r.y(), 0);
  EXPECT_GT(r.z(), 0);
}

TEST(DepthRenderer, AWallAtAKnownDistanceReadsItsExactDepth) {
  World w = make_flat_world({10, 10});
  // a wall whose face is at x = 5
  w.boxes.push_back(testing::make_box(BoxKind::kWall, 5.5, 5.0, -0.05, 2.0, 0.5, 4.0));
  const CameraConfig cam;
  const DepthRenderer r(w, cam);
  BasePose base;
  base.position = {2.0, 5.0, 0.3};
  const CameraPose pose = camera_pose(cam, base);
  const auto img = render(r, pose);
  const double expect = 5.0 - 2.25;
  int on_wall = 0;
  for (int v = 0; v < cam.height; ++v) {
    for (int u = 0; u < cam.width; ++u) {
      const Vec3 d = pose.rotation * pixel_ray(cam, u, v);
      // pixels whose ray meets the wall's face before the floor
      const Vec3 hit = pose.origin + d * expect;
      if (hit.z() <= 0.0 || std::abs(hit.y() - 5.0) > 3.9) continue;
      ASSERT_NEAR(img[v * cam.width + u], expect, 1e-4) << u << "," << v;
      ++on_wall;
    }
  }
  EXPECT_GT(on_wall, 30000);
}

TEST(DepthRenderer, AFlatFloorFollowsTheHorizonFormula) {
  const World w = make_flat_world({20, 20});
  const CameraConfig cam;
  const DepthRenderer r(w, cam);
  BasePose base;
  base.position = {10, 10, 0.3};
  const auto img = render(r, camera_pose(cam, base));
  const double h_cam = 0.42;
  int rows = 0;
  for (int v = cam.height / 2; v < cam.height; ++v) {
    const double expect = std::min(cam.clip, h_cam * cam.fy() / (v + 0.5 - 0.5 * cam.height));
    for (int u = 0; u < cam.width; ++u) ASSERT_NEAR(img[v * cam.width + u], expect, 1e-4 * expect) << v;
    ++rows;
  }
  // above the horizon nothing returns: the clip value
  for (int v = 0; v < cam.height / 2; ++v) EXPECT_EQ(img[v * cam.width + 7], static_cast<float>(cam.clip));
  EXPECT_EQ(rows, 90);
}

TEST(DepthRenderer, RolledPitchedBodiesAndYawedBoxesMatchTheAnalyticImage) {
  World w = make_flat_world({20, 20});
  Box box = testing::make_box(BoxKind::kBlock, 12.0, 10.6, 0.0, 0.7, 0.4, 0.25, 0.6);
  w.boxes.push_back(box);
  const CameraConfig cam;
  const DepthRenderer r(w, cam);
  for (const auto& [roll, pitch, yaw] : {std::tuple{0.4, 0.0, 0.1}, std::tuple{0.0, 0.3, -0.2},
                                        std::tuple{-0.6, -0.15, 0.3}, std::tuple{0.9, 0.2, 0.0}}) {
    BasePose base;
    base.position = {9.5, 10.0, 0.28};
    base.roll = roll, base.pitch = pitch, base.yaw = yaw;
    const CameraPose pose = camera_pose(cam, base);
    const auto img = render(r, pose);
    int bad = 0, box_px = 0;
    for (int v = 0; v < cam.height; ++v) {
      for (int u = 0; u < cam.width; ++u) {
        const double expect = analytic_depth(cam, pose, u, v, &box);
        box_px += expect < analytic_depth(cam, pose, u, v, nullptr) - 1e-6;
        bad += std::abs(img[v * cam.width + u] - expect) > 1e-3 * std::max(1.0, expect);
      }
    }
    EXPECT_GT(box_px, 1000) << roll << " " << pitch;  // the box is in view
    EXPECT_LT(bad, cam.width * cam.height / 1000) << roll << " " << pitch;  // edge pixels only
  }
}

TEST(DepthRenderer, AgreesWithEmbreeOnRandomWorldsAndPoses) {
  const CameraConfig cam;
  int64_t total = 0, agree = 0;
  for (uint64_t seed = 0; seed < 6; ++seed) {
    const World w = seed < 3 ? testing::random_world(seed, {8, 8}, 40)
                             : generate_world(load_family(seed == 3 ? "room" : "complex-2"), seed);
    const DepthRenderer r(w, cam);
    const bench::EmbreeScene embree(r.mesh());
    Rng rng(seed, 5);
    std::vector<float> ours(r.pixels()), ref(r.pixels());
    for (int k = 0; k < 5; ++k) {
      BasePose b;
      b.position = {rng.uniform(1, w.size.x() - 1), rng.uniform(1, w.size.y() - 1), rng.uniform(0.15, 0.45)};
      b.roll = rng.uniform(-0.5, 0.5);
      b.pitch = rng.uniform(-0.3, 0.3);
      b.yaw = rng.uniform(-kPi, kPi);
      const CameraPose pose = camera_pose(cam, b);
      r.render(pose, ours.data());
      embree.render(cam, pose, ref.data());
      for (int i = 0; i < r.pixels(); ++i) agree += std::abs(ours[i] - ref[i]) <= 0.01;
      total += r.pixels();
    }
  }
  EXPECT_GE(static_cast<double>(agree) / total, 0.995) << agree << " of " << total;
}

TEST(DepthRenderer, BatchEqualsOneByOne) {
  const World w = testing::random_world(3, {8, 8}, 30);
  const CameraConfig cam;
  const DepthRenderer r(w, cam);
  std::vector<CameraPose> poses;
  for (int k = 0; k < 6; ++k) {
    BasePose b;
    b.position = {1.0 + k, 4.0, 0.3};
    b.yaw = 0.5 * k;
    poses.push_back(camera_pose(cam, b));
  }
  std::vector<float> batch;
  r.render_batch(poses, batch);
  for (size_t k = 0; k < poses.size(); ++k) {
    const auto one = render(r, poses[k]);
    EXPECT_TRUE(std::equal(one.begin(), one.end(), batch.begin() + k * r.pixels()));
  }
}

}  // namespace hipan
