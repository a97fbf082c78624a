#include "hipan/world/maps.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../test_worlds.h"

namespace hipan {

namespace {

// the area of a box footprint inside a rectangle, by sutherland-hodgman clipping:
// an independent way to decide whether a box covers a cell
double clipped_area(const Box& b, double x0, double y0, double x1, double y1) {
  std::vector<Vec2> poly;
  for (const Vec2& c : b.corners()) poly.push_back(c);
  auto clip = [&](auto inside, auto cross) {
    std::vector<Vec2> out;
    for (size_t i = 0; i < poly.size(); ++i) {
      const Vec2 a = poly[i], c = poly[(i + 1) % poly.size()];
      if (inside(c)) {
        if (!inside(a)) out.push_back(cross(a, c));
        out.push_back(c);
      } else if (inside(a)) {
        out.push_back(cross(a, c));
      }
    }
    poly = out;
  };
  auto at_x = [](double x) {
    return [x](Vec2 a, Vec2 c) { return Vec2(x, a.y() + (c.y() - a.y()) * (x - a.x()) / (c.x() - a.x())); };
  };
  auto at_y = [](double y) {
    return [y](Vec2 a, Vec2 c) { return Vec2(a.x() + (c.x() - a.x()) * (y - a.y()) / (c.y() - a.y()), y); };
  };
  clip([&](Vec2 p) { return p.x() >= x0; }, at_x(x0));
  clip([&](Vec2 p) { return p.x() <= x1; }, at_x(x1));
  clip([&](Vec2 p) { return p.y() >= y0; }, at_y(y0));
  clip([&](Vec2 p) { return p.y() <= y1; }, at_y(y1));
  double area = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i], c = poly[(i + 1) % poly.size()];
    area += a.x() * c.y() - c.x() * a.y();
  }
  return 0.5 * std::abs(area);
}

}  // namespace

TEST(WorldMaps, MatchBruteForceOnRandomWorlds) {
  int checked_boxes = 0, mismatches = 0;
  for (uint64_t seed = 0; seed < 20; ++seed) {
    const World w = testing::random_world(seed);
    const WorldMaps m = WorldMaps::build(w);
    const double r = m.resolution;
    for (int iy = 0; iy < m.ny; ++iy) {
      for (int ix = 0; ix < m.nx; ++ix) {
        const double g = w.ground_height((ix + 0.5) * r, (iy + 0.5) * r);
        double elevation = g, ceiling = kNoCeiling;
        std::vector<const Box*> covering;
        for (const Box& b : w.boxes) {
          if (clipped_area(b, ix * r, iy * r, (ix + 1) * r, (iy + 1) * r) <= 1e-12) continue;
          covering.push_back(&b);
          elevation = std::max(elevation, b.top());
          if (b.top() > g) ceiling = std::min(ceiling, b.bottom());
        }
        checked_boxes += static_cast<int>(covering.size());
        const size_t c = m.index(ix, iy);
        EXPECT_NEAR(m.ground[c], g, 1e-6);
        EXPECT_NEAR(m.elevation[c], elevation, 1e-5);
        if (std::isinf(ceiling)) {
          EXPECT_TRUE(std::isinf(m.clearance[c]));
        } else {
          EXPECT_NEAR(m.clearance[c], std::max(0.0, ceiling - g), 1e-5);
        }
        // voxels: below the ground, or overlapping a covering box in z
        for (int iz = 0; iz < m.nz; ++iz) {
          const double z0 = m.z_bottom + iz * r, z1 = z0 + r;
          bool occ = z0 < g - 1e-9;
          for (const Box* b : covering) occ = occ || (b->bottom() < z1 - 1e-9 && b->top() > z0 + 1e-9);
          mismatches += occ != m.occupied(ix, iy, iz);
        }
      }
    }
  }
  EXPECT_GT(checked_boxes, 1000);
  EXPECT_EQ(mismatches, 0);
}

TEST(WorldMaps, TableGivesItsGapAndWallGivesZero) {
  World w = make_flat_world({4, 4});
  w.boxes.push_back(testing::make_box(BoxKind::kTable, 1.0, 1.0, 0.25, 0.30, 0.5, 0.4));
  w.boxes.push_back(testing::make_box(BoxKind::kWall, 3.0, 2.0, -0.05, 1.0, 0.1, 1.5));
  const WorldMaps m = WorldMaps::build(w);
  EXPECT_NEAR(m.clearance[m.index(10, 10)], 0.25, 1e-6);
  EXPECT_NEAR(m.elevation[m.index(10, 10)], 0.30, 1e-6);
  EXPECT_EQ(m.clearance[m.index(30, 20)], 0.0f);
  EXPECT_TRUE(std::isinf(m.clearance[m.index(20, 35)]));
  EXPECT_TRUE(m.occupied(10, 10, 2));   // 0.2-0.3 m layer holds the slab
  EXPECT_FALSE(m.occupied(10, 10, 1));  // 0.1-0.2 m is free under it
}

}  // namespace hipan
