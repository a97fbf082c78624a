#include "hipan/world/wfc.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "hipan/core/error.h"
#include "hipan/world/family.h"

namespace hipan {

namespace {

// the adjacency rule, read from the socket strings themselves
bool sockets_match(const TileVariant& a, int dir, const TileVariant& b) {
  std::string theirs = b.sockets[opposite(dir)];
  std::reverse(theirs.begin(), theirs.end());
  return a.sockets[dir] == theirs;
}

int violations(const TileSet& t, const WfcResult& r) {
  int bad = 0;
  for (int y = 0; y < r.ny; ++y) {
    for (int x = 0; x < r.nx; ++x) {
      if (x + 1 < r.nx) bad += !sockets_match(t.variants[r.at(x, y)], kEast, t.variants[r.at(x + 1, y)]);
      if (y + 1 < r.ny) bad += !sockets_match(t.variants[r.at(x, y)], kNorth, t.variants[r.at(x, y + 1)]);
    }
  }
  return bad;
}

}  // namespace

TEST(Wfc, AdjacencyRulesHoldInEveryMapOfEveryFamily) {
  for (const std::string& name : list_families()) {
    const FamilyConfig f = load_family(name);
    int restarts = 0;
    for (uint64_t seed = 0; seed < 100; ++seed) {
      const WfcResult r = generate_tiles(f, seed);
      ASSERT_EQ(violations(f.tiles, r), 0) << name << " seed " << seed;
      EXPECT_TRUE(wfc_rules_hold(f.tiles, r));
      restarts += r.restarts;
    }
    EXPECT_LT(restarts, 100) << name;  // contradictions are rare with these rules
  }
}

TEST(Wfc, RotationsTurnSocketsAndBlocksTogether) {
  const TileSet t = TileSet::from_config(ConfigReader::parse(R"(
tile_size: 2.0
tiles:
  - {name: half, rotations: [0, 90], sockets: [bb, bf, ff, fb],
     geometry: {type: obstructed, blocks: [[0, 0.5, 1, 1]]}}
)", "t.yaml"));
  ASSERT_EQ(t.variants.size(), 2u);
  const TileVariant& r = t.variants[1];  // a quarter turn clockwise: north half -> east half
  EXPECT_EQ(r.sockets[kEast], "bb");
  EXPECT_EQ(r.sockets[kSouth], "bf");
  const auto& b = r.geometry.blocks[0];
  EXPECT_DOUBLE_EQ(b[0], 0.5);
  EXPECT_DOUBLE_EQ(b[1], 0.0);
  EXPECT_DOUBLE_EQ(b[2], 1.0);
  EXPECT_DOUBLE_EQ(b[3], 1.0);
}

TEST(Wfc, SameSeedSameTiles) {
  const FamilyConfig f = load_family("complex-2");
  EXPECT_EQ(generate_tiles(f, 9).cells, generate_tiles(f, 9).cells);
  EXPECT_NE(generate_tiles(f, 9).cells, generate_tiles(f, 10).cells);
}

TEST(Wfc, UnsatisfiableRulesFailWithAClearError) {
  // "ab" needs a neighbour with "ba", which no tile has
  const TileSet t = TileSet::from_config(ConfigReader::parse(R"(
tiles:
  - {name: a, sockets: [ab, ab, ab, ab], geometry: {type: flat}}
)", "t.yaml"));
  WfcConfig config;
  config.max_restarts = 3;
  try {
    wfc_solve(t, 4, 4, 1, config);
    FAIL() << "expected a contradiction";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("could not be satisfied"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("3 restarts"), std::string::npos);
  }
}

TEST(Wfc, BadTileRulesNameTheField) {
  EXPECT_THROW(TileSet::from_config(ConfigReader::parse("tiles: []\n", "t.yaml")), Error);
  try {
    TileSet::from_config(ConfigReader::parse(
        "tiles:\n  - {name: a, sockets: [ff, ff], geometry: {type: flat}}\n", "t.yaml"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("tiles[0].sockets"), std::string::npos);
  }
}

}  // namespace hipan
