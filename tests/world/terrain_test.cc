#include "hipan/world/terrain.h"

#include <gtest/gtest.h>

#include "hipan/core/error.h"

namespace hipan {
namespace {

TerrainConfig small() {
  TerrainConfig c;
  c.levels = 3;
  c.tile_size = 4.0;
  c.border = 1.0;
  c.platform = 1.0;
  c.resolution = 0.05;
  return c;
}

int column_of(const TerrainConfig& c, TerrainType t) {
  for (size_t k = 0; k < c.types.size(); ++k) {
    if (c.types[k] == t) return static_cast<int>(k);
  }
  return -1;
}

TEST(Terrain, GridOfTilesWithFlatBorderAndMatchingEdges) {
  const TerrainConfig c = small();
  const Terrain t = make_terrain(c, 3);
  EXPECT_DOUBLE_EQ(t.world.size.x(), 2 * 1.0 + 3 * 4.0);
  EXPECT_DOUBLE_EQ(t.world.size.y(), 2 * 1.0 + 5 * 4.0);
  EXPECT_EQ(t.world.ground.nx, 280);
  EXPECT_NEAR(t.world.ground_height(0.3, 0.3), 0.0, 1e-9);  // the border
  // tile edges sit at 0 so tiles meet without cliffs (stairs and slopes)
  for (TerrainType type : {TerrainType::kSlope, TerrainType::kStairsUp, TerrainType::kStairsDown}) {
    const Vec2 ctr = t.tile_center(2, column_of(c, type));
    EXPECT_NEAR(t.world.ground_height(ctr.x() - 1.99, ctr.y()), 0.0, 0.05) << terrain_type_name(type);
  }
}

TEST(Terrain, HardnessGrowsWithTheLevel) {
  const TerrainConfig c = small();
  const Terrain t = make_terrain(c, 3);
  const int up = column_of(c, TerrainType::kStairsUp), down = column_of(c, TerrainType::kStairsDown);
  // the platform of stairs_up is the top: (tile - platform) / 2 = 1.5 m inward = 5 steps of 0.3 m
  for (int level = 0; level < 3; ++level) {
    const double h = c.step_height[0] + c.difficulty(level) * (c.step_height[1] - c.step_height[0]);
    const Vec2 cu = t.tile_center(level, up), cd = t.tile_center(level, down);
    EXPECT_NEAR(t.world.ground_height(cu.x(), cu.y()), 5 * h, 1e-5);
    EXPECT_NEAR(t.world.ground_height(cd.x(), cd.y()), -5 * h, 1e-5);
  }
  // slope summit rises with the level
  const int s = column_of(c, TerrainType::kSlope);
  const Vec2 s0 = t.tile_center(0, s), s2 = t.tile_center(2, s);
  EXPECT_NEAR(t.world.ground_height(s0.x(), s0.y()), 0.0, 1e-9);
  EXPECT_NEAR(t.world.ground_height(s2.x(), s2.y()), c.slope_max * 1.5, 1e-5);
  // holes: more of the tile is hole at higher levels, each hole_depth deep; platforms are whole
  const int hcol = column_of(c, TerrainType::kHoles);
  auto hole_share = [&](int level) {
    const Vec2 ctr = t.tile_center(level, hcol);
    int holes = 0, cells = 0;
    for (double u = -1.95; u < 2.0; u += 0.05) {
      for (double v = -1.95; v < 2.0; v += 0.05) {
        if (std::max(std::abs(u), std::abs(v)) <= 0.45) {  // inside the 1 m platform, clear of bilinear blending
          EXPECT_NEAR(t.world.ground_height(ctr.x() + u, ctr.y() + v), 0.0, 1e-9);
          continue;
        }
        if (std::max(std::abs(u), std::abs(v)) <= 0.5) continue;
        const auto& g = t.world.ground;
        const float z = g.at(static_cast<int>((ctr.x() + u) / g.resolution), static_cast<int>((ctr.y() + v) / g.resolution));
        ++cells;
        if (z < -c.hole_depth + 1e-6) ++holes;
      }
    }
    return static_cast<double>(holes) / cells;
  };
  EXPECT_LT(hole_share(0), hole_share(2));
  EXPECT_NEAR(hole_share(2), c.hole_fraction[1], 0.15);
}

TEST(Terrain, SameSeedSameGround) {
  const Terrain a = make_terrain(small(), 5), b = make_terrain(small(), 5), d = make_terrain(small(), 6);
  EXPECT_EQ(a.world.ground.heights, b.world.ground.heights);
  EXPECT_NE(a.world.ground.heights, d.world.ground.heights);
}

// issue #45: the obstacle column: walls, posts and a bar outside the platform and inside the tile,
// more of them higher up, the bar lower; no other column has boxes
TEST(Terrain, TheObstacleColumnHasWallsPostsAndABarOffThePlatform) {
  TerrainConfig c = small();
  c.tile_size = 5.0;
  c.platform = 1.6;
  c.types = {TerrainType::kFlat, TerrainType::kObstacles};
  const Terrain t = make_terrain(c, 7);
  ASSERT_FALSE(t.world.boxes.empty());
  std::array<int, 3> walls{}, bars{};
  for (const Box& b : t.world.boxes) {
    int level = -1, column = -1;
    ASSERT_TRUE(t.tile_of(b.center.x(), b.center.y(), &level, &column));
    EXPECT_EQ(c.types[column], TerrainType::kObstacles);
    const Vec2 ctr = t.tile_center(level, column);
    const double keep = c.platform / 2 + 0.2;
    EXPECT_FALSE(b.overlaps_rect(ctr.x() - keep, ctr.y() - keep, ctr.x() + keep, ctr.y() + keep));
    const Vec2 half = b.aabb_half();
    EXPECT_LE(std::abs(b.center.x() - ctr.x()) + half.x(), c.tile_size / 2 + 1e-9);
    EXPECT_LE(std::abs(b.center.y() - ctr.y()) + half.y(), c.tile_size / 2 + 1e-9);
    if (b.kind == BoxKind::kFloating) {
      ++bars[level];
      const double clearance = c.bar_clearance[0] + c.difficulty(level) * (c.bar_clearance[1] - c.bar_clearance[0]);
      EXPECT_NEAR(b.bottom(), clearance, 1e-9);
    } else {
      ++walls[level];
      EXPECT_LT(b.bottom(), -0.01);  // standing in the rough ground
      EXPECT_NEAR(b.top(), c.wall_height, 1e-9);
    }
  }
  EXPECT_EQ(bars, (std::array<int, 3>{1, 1, 1}));
  EXPECT_GT(walls[2], walls[0]);  // 4 + 6 against 2 + 2 (a box that does not fit in 20 draws is left out)
  // the other tiles' ground is what it was without the obstacle column's boxes
  TerrainConfig plain = c;
  plain.types = {TerrainType::kFlat, TerrainType::kFlat};
  const Terrain p = make_terrain(plain, 7);
  const Vec2 flat = t.tile_center(1, 0);
  EXPECT_EQ(t.world.ground_height(flat.x() + 1.3, flat.y() + 0.7), p.world.ground_height(flat.x() + 1.3, flat.y() + 0.7));
  EXPECT_TRUE(p.world.boxes.empty());
  const TerrainConfig read = TerrainConfig::from_config(
      ConfigReader::parse("types: [obstacles]\nobstacles:\n  walls: [1, 3]\n  bar_clearance: [0.35, 0.25]\n", "t.yaml"));
  EXPECT_EQ(read.types, std::vector<TerrainType>{TerrainType::kObstacles});
  EXPECT_EQ(read.walls[1], 3.0);
  EXPECT_EQ(read.bar_clearance[1], 0.25);
  EXPECT_THROW(TerrainConfig::from_config(ConfigReader::parse("obstacles:\n  wals: [1, 3]\n", "t.yaml")), Error);
}

TEST(Terrain, ConfigRefusesUnknownTypes) {
  const ConfigReader c = ConfigReader::parse("types: [flat, lava]\n", "terrain.yaml");
  EXPECT_THROW(TerrainConfig::from_config(c), std::exception);
}

}  // namespace
}  // namespace hipan
