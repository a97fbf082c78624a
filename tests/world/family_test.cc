#include "hipan/world/family.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <nlohmann/json.hpp>

#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/world/world_io.h"
#include "../test_dirs.h"

namespace hipan {

namespace fs = std::filesystem;

TEST(Family, AllPaperFamiliesExist) {
  const auto names = list_families();
  for (const char* n : {"train", "corridor", "room", "complex-1", "complex-2"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  }
  EXPECT_EQ(load_family("train").training_seeds.size(), 6u);  // SPEC §2: six training worlds
}

// issue #44: the worlds trained on, the held-out validation worlds and the benchmark's are apart: the
// benchmark evaluates each family's benchmark seed and the next ones (eval nav --worlds, up to 10)
TEST(Family, TrainingHeldOutAndBenchmarkSeedsAreDisjoint) {
  const FamilyConfig train = load_family("train");
  ASSERT_FALSE(train.heldout_seeds.empty());
  std::set<uint64_t> benchmark;
  for (const char* n : {"corridor", "room", "complex-1", "complex-2"}) {
    for (uint64_t k = 0; k < 10; ++k) benchmark.insert(load_family(n).benchmark_seed + k);
  }
  const std::set<uint64_t> trained(train.training_seeds.begin(), train.training_seeds.end());
  for (uint64_t s : train.training_seeds) EXPECT_EQ(benchmark.count(s), 0u) << "training seed " << s;
  for (uint64_t s : train.heldout_seeds) {
    EXPECT_EQ(benchmark.count(s), 0u) << "held-out seed " << s;
    EXPECT_EQ(trained.count(s), 0u) << "held-out seed " << s;
  }
  // every benchmark family has held-out worlds of its own (SPEC Departures 11), apart from every
  // benchmark range and the training seeds
  for (const char* n : {"corridor", "room", "complex-1", "complex-2"}) {
    const FamilyConfig f = load_family(n);
    EXPECT_GE(f.heldout_seeds.size(), 6u) << n;
    for (uint64_t s : f.heldout_seeds) {
      EXPECT_EQ(benchmark.count(s), 0u) << n << " held-out seed " << s;
      EXPECT_EQ(trained.count(s), 0u) << n << " held-out seed " << s;
    }
  }
}

TEST(Family, SameFamilyAndSeedGiveByteIdenticalFiles) {
  const testing::TempDir dir("family");
  const fs::path a = dir / "a.json";
  const fs::path b = dir / "b.json";
  for (const std::string& name : list_families()) {
    const FamilyConfig f = load_family(name);
    save_world(generate_world(f, 77), a);
    save_world(generate_world(load_family(name), 77), b);
    EXPECT_EQ(read_file(a), read_file(b)) << name;
    save_world(generate_world(f, 78), b);
    EXPECT_NE(read_file(a), read_file(b)) << name;
  }
}

TEST(Family, UnknownFamilyIsAUsageError) {
  EXPECT_THROW(load_family("forest"), UsageError);
}

namespace {

struct Census {
  int walls{0}, tables{0}, floating{0}, tiles{0};
  int overhangs_in_middle{0}, overhangs{0};
};

Census census(const World& w) {
  Census c;
  for (const Box& b : w.boxes) {
    c.walls += b.kind == BoxKind::kWall;
    c.tables += b.kind == BoxKind::kTable;
    c.floating += b.kind == BoxKind::kFloating;
    c.tiles += b.kind == BoxKind::kTile;
    if (b.kind == BoxKind::kFloating || (b.kind == BoxKind::kTable && b.half_extents.z() < 0.1)) {
      ++c.overhangs;
      const double fx = b.center.x() / w.size.x(), fy = b.center.y() / w.size.y();
      c.overhangs_in_middle += fx > 0.25 && fx < 0.75 && fy > 0.25 && fy < 0.75;
    }
  }
  return c;
}

}  // namespace

TEST(Family, FamiliesHaveTheirCharacter) {
  // paper §V-A: corridor = walls and dead ends, no overhangs; room = overhangs in the
  // middle; complex = dense clutter with overhangs
  for (uint64_t seed = 0; seed < 20; ++seed) {
    const Census corridor = census(generate_world(load_family("corridor"), seed));
    EXPECT_GE(corridor.walls, 10);
    EXPECT_EQ(corridor.overhangs, 0);
    const Census room = census(generate_world(load_family("room"), seed));
    EXPECT_GE(room.walls, 12);
    EXPECT_GE(room.overhangs, 4);
    EXPECT_EQ(room.overhangs_in_middle, room.overhangs);
    const Census c1 = census(generate_world(load_family("complex-1"), seed));
    const Census c2 = census(generate_world(load_family("complex-2"), seed));
    EXPECT_GE(c1.overhangs, 6);
    EXPECT_GT(c2.walls + c2.tiles, corridor.walls / 2);
    EXPECT_GE(c2.overhangs, c1.overhangs - 2);
  }
}

TEST(Family, GeneratedBoxesStayInsideTheWorld) {
  for (const std::string& name : list_families()) {
    const World w = generate_world(load_family(name), 5);
    for (const Box& b : w.boxes) {
      for (const Vec2& c : b.corners()) {
        EXPECT_GE(c.x(), -1e-9);
        EXPECT_GE(c.y(), -1e-9);
        EXPECT_LE(c.x(), w.size.x() + 1e-9);
        EXPECT_LE(c.y(), w.size.y() + 1e-9);
      }
    }
  }
}

// the long walls of a world (over half its side), in order: each one's extent along its own axis
// and the length of the side it runs along
struct WallSpan {
  double lo, hi, side;
};
std::vector<WallSpan> long_wall_spans(const World& w) {
  std::vector<WallSpan> spans;
  for (const Box& b : w.boxes) {
    if (b.kind != BoxKind::kWall || 2 * b.half_extents.x() <= 0.5 * w.size.x()) continue;
    const bool along_x = std::abs(std::cos(b.yaw)) > 0.5;
    WallSpan s{1e9, -1e9, along_x ? w.size.x() : w.size.y()};
    for (const Vec2& c : b.corners()) s.lo = std::min(s.lo, along_x ? c.x() : c.y()), s.hi = std::max(s.hi, along_x ? c.x() : c.y());
    spans.push_back(s);
  }
  return spans;
}

// issue #24: barriers are long walls across the world, each flush with one edge and open at the
// other, the open ends alternating, with pockets standing on them; a family without them draws
// nothing for them, so its worlds stay as they were
TEST(Family, BarriersCrossTheWorldFromAlternateEdgesWithPocketsOnThem) {
  // the shipped corridor has centred barriers (issue #24): start from it without them
  FamilyConfig f = load_family("corridor");
  const PlacementConfig defaults;
  f.placement.barriers = 0;
  f.placement.barrier_anchor = defaults.barrier_anchor;
  f.placement.barrier_coverage = defaults.barrier_coverage;
  const FamilyConfig base = f;
  const World before = generate_world(f, 7);
  f.placement.barriers = 2;
  f.placement.barrier_pockets = 2;
  f.placement.segments = f.placement.dead_ends = 0;
  for (uint64_t seed : {1, 2, 3, 4}) {
    const World w = generate_world(f, seed);
    std::vector<const Box*> long_walls;
    for (const Box& b : w.boxes) {
      if (b.kind == BoxKind::kWall && 2 * b.half_extents.x() > 0.6 * w.size.x()) long_walls.push_back(&b);
    }
    ASSERT_EQ(long_walls.size(), 2u) << "seed " << seed;
    // parallel, each touching one edge of the world, the two from opposite edges
    const double yaw = long_walls[0]->yaw;
    EXPECT_NEAR(std::abs(std::sin(yaw - long_walls[1]->yaw)), 0.0, 1e-9);
    const bool along_x = std::abs(std::cos(yaw)) > 0.5;
    auto lo = [&](const Box* b) {
      double m = 1e9;
      for (const Vec2& c : b->corners()) m = std::min(m, along_x ? c.x() : c.y());
      return m;
    };
    auto hi = [&](const Box* b) {
      double m = -1e9;
      for (const Vec2& c : b->corners()) m = std::max(m, along_x ? c.x() : c.y());
      return m;
    };
    const double side = along_x ? w.size.x() : w.size.y();
    const bool first_low = lo(long_walls[0]) < 1e-6, second_low = lo(long_walls[1]) < 1e-6;
    EXPECT_NE(first_low, second_low) << "seed " << seed;
    for (const Box* b : long_walls) EXPECT_TRUE(lo(b) < 1e-6 || hi(b) > side - 1e-6) << "seed " << seed;
    // the pockets: short walls perpendicular to the barriers
    int pockets = 0;
    for (const Box& b : w.boxes) {
      if (b.kind == BoxKind::kWall && &b != long_walls[0] && &b != long_walls[1] &&
          std::abs(std::cos(b.yaw - yaw)) < 1e-6) {
        ++pockets;
      }
    }
    EXPECT_EQ(pockets, 2 * 2 * 2) << "seed " << seed;  // two walls a pocket, two pockets a barrier
  }
  // anchored at the centre: open at both ends, a gap beyond the border margin at each
  f.placement.barrier_anchor = "centre";
  for (uint64_t seed : {1, 2}) {
    const std::vector<WallSpan> spans = long_wall_spans(generate_world(f, seed));
    EXPECT_EQ(spans.size(), 2u) << "seed " << seed;
    for (const WallSpan& s : spans) {
      EXPECT_GT(s.lo, f.placement.border_margin) << "seed " << seed;
      EXPECT_LT(s.hi, s.side - f.placement.border_margin) << "seed " << seed;
    }
  }
  // mixed: the first closed at an edge, the second open at both ends
  f.placement.barrier_anchor = "mixed";
  for (uint64_t seed : {1, 2, 3}) {
    const std::vector<WallSpan> spans = long_wall_spans(generate_world(f, seed));
    ASSERT_EQ(spans.size(), 2u) << "seed " << seed;
    EXPECT_TRUE(spans[0].lo < 1e-6 || spans[0].hi > spans[0].side - 1e-6) << "seed " << seed;
    EXPECT_GT(spans[1].lo, f.placement.border_margin) << "seed " << seed;
    EXPECT_LT(spans[1].hi, spans[1].side - f.placement.border_margin) << "seed " << seed;
  }
  // without barriers their settings draw nothing: the world is the family's own
  f = base;
  f.placement.barrier_pockets = 5;
  f.placement.barrier_coverage = {0.3, 0.4};
  EXPECT_EQ(world_to_json(generate_world(f, 7)).dump(), world_to_json(before).dump());
  f.placement.barriers = 1;
  EXPECT_NE(world_to_json(generate_world(f, 7)).dump(), world_to_json(before).dump());
}

// issue #24: with border_walls the world's four edges are walls, each spanning its side inside the
// world, so a barrier closed at an edge meets something a range scan sees
TEST(Family, BorderWallsLineTheWorldsFourEdgesInsideIt) {
  FamilyConfig f = load_family("room");
  ASSERT_FALSE(f.placement.border_walls);
  f.placement.border_walls = true;
  const World w = generate_world(f, 3);
  const double X = w.size.x(), Y = w.size.y(), t = f.placement.wall_thickness, eps = 1e-9;
  int bottom = 0, top = 0, left = 0, right = 0;
  for (const Box& b : w.boxes) {
    if (b.kind != BoxKind::kWall) continue;
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (const Vec2& c : b.corners()) {
      x0 = std::min(x0, c.x()), x1 = std::max(x1, c.x()), y0 = std::min(y0, c.y()), y1 = std::max(y1, c.y());
    }
    EXPECT_TRUE(x0 > -eps && x1 < X + eps && y0 > -eps && y1 < Y + eps);  // nothing beyond the world
    const bool spans_x = x0 < eps && x1 > X - eps, spans_y = y0 < eps && y1 > Y - eps;
    bottom += spans_x && y1 < t + eps, top += spans_x && y0 > Y - t - eps;
    left += spans_y && x1 < t + eps, right += spans_y && x0 > X - t - eps;
  }
  EXPECT_EQ(bottom, 1);
  EXPECT_EQ(top, 1);
  EXPECT_EQ(left, 1);
  EXPECT_EQ(right, 1);
}

}  // namespace hipan
