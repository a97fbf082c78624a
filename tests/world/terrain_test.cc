#include "hipan/world/terrain.h"

#include <gtest/gtest.h>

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

TEST(Terrain, ConfigRefusesUnknownTypes) {
  const ConfigReader c = ConfigReader::parse("types: [flat, lava]\n", "terrain.yaml");
  EXPECT_THROW(TerrainConfig::from_config(c), std::exception);
}

}  // namespace
}  // namespace hipan
