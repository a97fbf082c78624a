#include "hipan/plan/traversability.h"

#include <gtest/gtest.h>

#include "../test_worlds.h"

namespace hipan {

namespace {

struct Fixture {
  World world;
  WorldMaps maps;
  RobotShape shape;
  Traversability trav;
  explicit Fixture(World w) : world(std::move(w)), maps(WorldMaps::build(world)), trav(Traversability::build(maps, shape)) {}
  Passage at(double x, double y, double heading) const {
    return trav.passage[trav.index(trav.heading_class(heading), maps.cell_x(x), maps.cell_y(y))];
  }
  size_t idx(double x, double y, double heading) const {
    return trav.index(trav.heading_class(heading), maps.cell_x(x), maps.cell_y(y));
  }
};

}  // namespace

TEST(Traversability, OpenGroundIsFreeToStandAwayFromTheBorder) {
  const Fixture f(make_flat_world({6, 6}));
  EXPECT_EQ(f.at(3, 3, 0), Passage::kFree);
  EXPECT_TRUE(f.trav.standing[f.maps.index(30, 30)]);
  EXPECT_EQ(f.at(0.05, 3, 0), Passage::kBlocked);  // the body would leave the map
}

TEST(Traversability, WallsBlockAndLowTablesNeedACrouch) {
  World w = make_flat_world({8, 6});
  w.boxes.push_back(testing::make_box(BoxKind::kWall, 2.0, 3.0, -0.05, 1.0, 0.1, 2.0));
  // a 2 x 2 m slab 0.26 m above the ground: the standing go1 (top 0.36 m) does not fit
  w.boxes.push_back(testing::make_box(BoxKind::kTable, 5.0, 3.0, 0.26, 0.30, 1.0, 1.0));
  // a floating box too low for any posture
  w.boxes.push_back(testing::make_box(BoxKind::kFloating, 7.0, 1.0, 0.12, 0.8, 0.6, 0.6));
  const Fixture f(w);
  EXPECT_EQ(f.at(2.0, 3.0, 0), Passage::kBlocked);
  EXPECT_EQ(f.at(5.0, 3.0, 0), Passage::kNeedsPosture);
  const size_t i = f.idx(5.0, 3.0, 0);
  const double h = f.trav.height[i];
  EXPECT_LE(h + f.shape.config().half_thickness + f.shape.config().margin, 0.26 + 1e-6);
  EXPECT_GE(h, 0.10);
  EXPECT_EQ(f.at(7.0, 1.0, 0), Passage::kBlocked);
  EXPECT_EQ(f.at(5.0, 5.5, 0), Passage::kFree);
}

TEST(Traversability, NarrowGapsBlockAndWideOnesPass) {
  for (const double gap : {0.4, 1.2}) {
    World w = make_flat_world({6, 6});
    // two walls across x = 3 leaving a gap centred at y = 3
    const double half = 0.5 * gap;
    w.boxes.push_back(testing::make_box(BoxKind::kWall, 3.0, 0.5 * (3 - half), -0.05, 1, 0.1, 0.5 * (3 - half)));
    w.boxes.push_back(testing::make_box(BoxKind::kWall, 3.0, 3 + half + 0.5 * (3 - half), -0.05, 1, 0.1, 0.5 * (3 - half)));
    const Fixture f(w);
    // heading along +x, through the gap
    EXPECT_EQ(f.at(3.0, 3.0, 0) != Passage::kBlocked, gap > 1.0) << gap;
    // lengthwise in the wall's line: the body fits only into the wide gap
    EXPECT_EQ(f.at(3.0, 3.0, kPi / 2) != Passage::kBlocked, gap > 1.0) << gap;
  }
}

TEST(Traversability, TiltPassesWhereOnlyOneSideIsLow) {
  // a shelf over the right half of a corridor: the body passes rolled, left side up
  World w = make_flat_world({8, 4});
  w.boxes.push_back(testing::make_box(BoxKind::kWall, 4.0, 1.05, -0.05, 1.0, 4.0, 0.1));
  w.boxes.push_back(testing::make_box(BoxKind::kWall, 4.0, 2.75, -0.05, 1.0, 4.0, 0.1));
  // corridor free between y = 1.15 and y = 2.65; a shelf over y in [1.1, 1.9], too low
  // for the deepest crouch (top 0.16 m + margin) but not for a side lowered by rolling
  w.boxes.push_back(testing::make_box(BoxKind::kFloating, 4.0, 1.5, 0.17, 0.6, 1.0, 0.4));
  const Fixture f(w);
  int tilted = 0, crouched = 0;
  for (double y = 1.5; y <= 2.4; y += 0.1) {
    const Passage p = f.at(4.0, y, 0);
    if (p != Passage::kNeedsPosture) continue;
    const size_t i = f.idx(4.0, y, 0);
    tilted += f.trav.roll[i] != 0.0f;
    crouched += f.trav.roll[i] == 0.0f;
  }
  EXPECT_EQ(crouched, 0);
  EXPECT_GT(tilted, 0);
  // and a robot right under the shelf cannot pass at all
  EXPECT_EQ(f.at(4.0, 1.5, 0), Passage::kBlocked);
}

}  // namespace hipan
