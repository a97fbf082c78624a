#include "hipan/plan/search.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hipan/core/rng.h"

namespace hipan {

namespace {

// a traversability grid with random blocked cells, the same at every heading
Traversability random_grid(uint64_t seed, int n, double blocked) {
  Rng rng(seed);
  Traversability t;
  t.nx = t.ny = n;
  t.headings = 4;
  t.resolution = 0.1;
  t.passage.assign(static_cast<size_t>(4) * n * n, Passage::kFree);
  for (int iy = 0; iy < n; ++iy) {
    for (int ix = 0; ix < n; ++ix) {
      if (!rng.bernoulli(blocked)) continue;
      for (int k = 0; k < 4; ++k) t.passage[t.index(k, ix, iy)] = Passage::kBlocked;
    }
  }
  t.height.assign(t.passage.size(), 0.3f);
  t.roll.assign(t.passage.size(), 0.0f);
  t.standing.assign(static_cast<size_t>(n) * n, 1);
  return t;
}

}  // namespace

TEST(Search, AStarMatchesDijkstraOnSmallGrids) {
  int compared = 0;
  for (uint64_t seed = 0; seed < 200; ++seed) {
    const Traversability t = random_grid(seed, 20, 0.3);
    Rng rng(seed, 1);
    const int a = static_cast<int>(rng.uniform_int(400)), b = static_cast<int>(rng.uniform_int(400));
    if (!t.passable(0, a % 20, a / 20) || !t.passable(0, b % 20, b / 20)) continue;
    // weights too: the gvd search multiplies cell costs
    std::vector<float> w(400);
    for (auto& x : w) x = static_cast<float>(rng.uniform(1.0, 4.0));
    for (const std::vector<float>* weights : {static_cast<std::vector<float>*>(nullptr), &w}) {
      const GridPath d = dijkstra(t, a, b, weights), s = astar(t, a, b, weights);
      ASSERT_EQ(d.found, s.found);
      if (!d.found) continue;
      EXPECT_NEAR(d.cost, s.cost, 1e-9);
      ++compared;
    }
  }
  EXPECT_GT(compared, 100);
}

TEST(Search, AnyAngleIsNoLongerThanTheGridPathAndNoShorterThanStraight) {
  int compared = 0;
  for (uint64_t seed = 0; seed < 100; ++seed) {
    const Traversability t = random_grid(seed, 30, 0.2);
    Rng rng(seed, 2);
    const int a = static_cast<int>(rng.uniform_int(900)), b = static_cast<int>(rng.uniform_int(900));
    const GridPath grid = astar(t, a, b);
    const GridPath any = any_angle(t, a, b);
    ASSERT_EQ(grid.found, any.found);
    if (!grid.found || a == b) continue;
    const double straight = std::hypot(a % 30 - b % 30, a / 30 - b / 30) * t.resolution;
    EXPECT_LE(any.length, grid.length + 1e-9);
    EXPECT_GE(any.length, straight - 1e-9);
    for (size_t i = 1; i < any.cells.size(); ++i) {
      EXPECT_TRUE(line_of_sight(t, any.cells[i - 1], any.cells[i]));
    }
    ++compared;
  }
  EXPECT_GT(compared, 50);
}

TEST(Search, OpenGridGivesTheStraightLine) {
  const Traversability t = random_grid(0, 30, 0.0);
  const GridPath p = any_angle(t, 0, 29 * 30 + 17);
  ASSERT_TRUE(p.found);
  EXPECT_NEAR(p.length, std::hypot(17, 29) * 0.1, 1e-9);
  EXPECT_EQ(p.cells.size(), 2u);
}

TEST(Search, SegmentWalkVisitsEveryCrossedCell) {
  std::vector<std::pair<int, int>> cells;
  for_each_cell_on_segment(0, 0, 3, 1, [&](int x, int y) { cells.push_back({x, y}); });
  // from (0.5, 0.5) to (3.5, 1.5): crosses x = 1, then passes exactly through the corner (2, 1)
  const std::vector<std::pair<int, int>> expect = {{0, 0}, {1, 0}, {2, 1}, {3, 1}};
  EXPECT_EQ(cells, expect);
  cells.clear();
  for_each_cell_on_segment(0, 0, 2, 2, [&](int x, int y) { cells.push_back({x, y}); });
  EXPECT_EQ(cells.size(), 3u);  // the diagonal through two corners
  cells.clear();
  for_each_cell_on_segment(3, 1, 0, 0, [&](int x, int y) { cells.push_back({x, y}); });
  const std::vector<std::pair<int, int>> back = {{3, 1}, {2, 1}, {1, 0}, {0, 0}};
  EXPECT_EQ(cells, back);  // the same cells walked backwards
}

// the progress term's potential (issue #44): one dijkstra from the goal gives every cell's cost of
// the search's own path to the goal, +inf behind a wall
TEST(Search, CostToGoIsTheSearchsPathCostFromEveryCell) {
  int compared = 0;
  for (uint64_t seed = 0; seed < 40; ++seed) {
    const Traversability t = random_grid(seed, 20, 0.3);
    Rng rng(seed, 2);
    const int goal = static_cast<int>(rng.uniform_int(400));
    const std::vector<float> field = cost_to_go(t, goal);
    ASSERT_EQ(field.size(), 400u);
    for (int k = 0; k < 10; ++k) {
      const int from = static_cast<int>(rng.uniform_int(400));
      const GridPath d = dijkstra(t, from, goal);
      if (!t.passable(0, from % 20, from / 20) || !t.passable(0, goal % 20, goal / 20) || !d.found) {
        if (from != goal) EXPECT_TRUE(std::isinf(field[from])) << "seed " << seed << " cell " << from;
        continue;
      }
      EXPECT_NEAR(field[from], d.cost, 1e-4) << "seed " << seed << " cell " << from;
      ++compared;
    }
  }
  EXPECT_GT(compared, 100);
  Traversability walled = random_grid(0, 10, 0.0);
  for (int iy = 0; iy < 10; ++iy) {
    for (int k = 0; k < 4; ++k) walled.passage[walled.index(k, 5, iy)] = Passage::kBlocked;
  }
  const std::vector<float> f = cost_to_go(walled, 0);
  EXPECT_FLOAT_EQ(f[0], 0.0f);
  EXPECT_NEAR(f[4], 0.4, 1e-6);  // four cells along x
  EXPECT_NEAR(f[4 + 4 * 10], 0.4 * std::sqrt(2.0), 1e-6);  // four diagonal moves
  EXPECT_TRUE(std::isinf(f[9]));  // behind the wall
  EXPECT_TRUE(std::isinf(cost_to_go(walled, -1)[0]));  // a goal off the grid reaches nothing
}

TEST(Search, ComponentsSeparateWalledOffRegions) {
  Traversability t = random_grid(0, 10, 0.0);
  for (int iy = 0; iy < 10; ++iy) {
    for (int k = 0; k < 4; ++k) t.passage[t.index(k, 5, iy)] = Passage::kBlocked;
  }
  const auto comp = connected_components(t);
  EXPECT_NE(comp[0], comp[9]);
  EXPECT_EQ(comp[0], comp[4 + 90]);
  EXPECT_EQ(comp[5], -1);
}

}  // namespace hipan
