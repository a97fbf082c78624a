#include "hipan/sense/local_maps.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../test_worlds.h"

namespace hipan {

namespace {

// brute force: world point of each crop cell, then the map cell and voxel holding it
float brute_occupancy(const WorldMaps& m, double wx, double wy, double wz) {
  if (wx < 0 || wy < 0 || wx >= m.nx * m.resolution || wy >= m.ny * m.resolution) return 1.0f;
  const int ix = m.cell_x(wx), iy = m.cell_y(wy);
  const int iz = static_cast<int>(std::floor((wz - m.z_bottom) / m.resolution));
  if (iz < 0) return 1.0f;
  if (iz >= m.nz) return 0.0f;
  return m.occupied(ix, iy, iz) ? 1.0f : 0.0f;
}

}  // namespace

TEST(LocalMaps, CropsMatchBruteForce) {
  const LocalMapsConfig c;
  ASSERT_EQ(c.map3d_size(), 14 * 11 * 11);
  ASSERT_EQ(c.map25d_size(), 31 * 21);
  std::vector<float> m3(c.map3d_size()), m25(c.map25d_size());
  int mismatches = 0, occupied = 0;
  for (uint64_t seed = 0; seed < 10; ++seed) {
    const World w = testing::random_world(seed, {6, 5}, 30);
    const WorldMaps maps = WorldMaps::build(w);
    Rng rng(seed, 3);
    for (int k = 0; k < 20; ++k) {
      // some poses near the edge, so outside cells are exercised
      const PlanarPose p{rng.uniform(0.2, 5.8), rng.uniform(0.2, 4.8), rng.uniform(-kPi, kPi)};
      crop_local_maps(maps, c, p, m3.data(), m25.data());
      const double g0 = maps.ground[maps.index(maps.cell_x(p.x), maps.cell_y(p.y))];
      for (int ix = 0; ix < 14; ++ix) {
        for (int iy = 0; iy < 11; ++iy) {
          const double lx = -0.4 + 0.1 * ix, ly = -0.5 + 0.1 * iy;
          const double wx = p.x + std::cos(p.yaw) * lx - std::sin(p.yaw) * ly;
          const double wy = p.y + std::sin(p.yaw) * lx + std::cos(p.yaw) * ly;
          for (int iz = 0; iz < 11; ++iz) {
            const float expect = brute_occupancy(maps, wx, wy, g0 + 0.1 + 0.1 * iz);
            mismatches += m3[(ix * 11 + iy) * 11 + iz] != expect;
            occupied += expect > 0;
          }
        }
      }
      for (int ix = 0; ix < 31; ++ix) {
        for (int iy = 0; iy < 21; ++iy) {
          const double lx = -1.0 + 0.1 * ix, ly = -1.0 + 0.1 * iy;
          const double wx = p.x + std::cos(p.yaw) * lx - std::sin(p.yaw) * ly;
          const double wy = p.y + std::sin(p.yaw) * lx + std::cos(p.yaw) * ly;
          float expect = 1.0f;
          if (wx >= 0 && wy >= 0 && wx < 6 && wy < 5) {
            expect = std::clamp(static_cast<float>(maps.elevation[maps.index(maps.cell_x(wx), maps.cell_y(wy))] - g0), -1.0f, 1.0f);
          }
          mismatches += std::abs(m25[ix * 21 + iy] - expect) > 1e-6f;
        }
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(occupied, 1000);
}

TEST(LocalMaps, AreYawAlignedAndOutsideIsOccupied) {
  World w = make_flat_world({6, 6});
  // a block 0.5 m north of the robot; facing north it is straight ahead (+x of the crop)
  w.boxes.push_back(testing::make_box(BoxKind::kBlock, 3.0, 3.55, -0.05, 0.5, 0.5, 0.1));
  const WorldMaps maps = WorldMaps::build(w);
  const LocalMapsConfig c;
  std::vector<float> m3(c.map3d_size()), m25(c.map25d_size());
  crop_local_maps(maps, c, {3.05, 3.05, kPi / 2}, m3.data(), m25.data());
  // x = +0.5 m is crop row ix = 9 (from -0.4), y = 0 is iy = 5; z = 0.2 m is iz = 1 (from 0.1)
  EXPECT_EQ(m3[(9 * 11 + 5) * 11 + 1], 1.0f);
  EXPECT_EQ(m3[(9 * 11 + 5) * 11 + 5], 0.0f);  // above the 0.5 m block: free
  EXPECT_EQ(m3[(2 * 11 + 5) * 11 + 1], 0.0f);  // behind the robot is free
  EXPECT_NEAR(m25[15 * 21 + 10], 0.5f, 1e-6);   // 2.5d: x = +0.5 m is ix = 15
  EXPECT_NEAR(m25[5 * 21 + 10], 0.0f, 1e-6);
  // at the world's corner, facing out: beyond the edge reads occupied / the clip
  crop_local_maps(maps, c, {0.15, 0.15, -3 * kPi / 4}, m3.data(), m25.data());
  EXPECT_EQ(m3[(13 * 11 + 5) * 11 + 5], 1.0f);
  EXPECT_EQ(m25[30 * 21 + 10], 1.0f);
}

TEST(LocalMaps, HeightScanIsBaseMinusTerrain) {
  World w = make_flat_world({4, 4});
  w.boxes.push_back(testing::make_box(BoxKind::kBlock, 2.5, 2.0, -0.05, 0.2, 0.2, 0.5));
  const WorldMaps maps = WorldMaps::build(w);
  const LocalMapsConfig c;
  std::vector<float> scan(c.scan_size());
  height_scan(maps, c, {2.05, 2.05, 0.0}, 0.3, scan.data());
  EXPECT_NEAR(scan[8 * 11 + 5], 0.3f, 1e-6);   // under the base: flat ground
  EXPECT_NEAR(scan[13 * 11 + 5], 0.1f, 1e-6);  // 0.5 m ahead: the 0.2 m block
}

}  // namespace hipan
