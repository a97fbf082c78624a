#include "hipan/tasks/command_curriculum.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hipan {
namespace {

using Errors = std::array<double, kNumCommands>;
const Errors kGood{0.01, 0.01, 0.01, 0.001, 0.01};
const Errors kBad{0.5, 0.01, 0.01, 0.001, 0.01};

TEST(CommandCurriculum, StartsWithOneCellAroundTheStartCommand) {
  CurriculumConfig cfg;
  cfg.initial_planar_bins = 0;
  CommandCurriculum c(cfg);
  EXPECT_EQ(c.num_cells(), 7 * 5 * 7 * 6 * 9);
  const int start = c.cell_of({0, 0, 0, 0.28, 0});
  int open = 0;
  for (int i = 0; i < c.num_cells(); ++i) open += c.weight(i) > 0;
  EXPECT_EQ(open, 1);
  EXPECT_GT(c.weight(start), 0);
  Rng rng(1);
  for (int k = 0; k < 100; ++k) {
    std::array<double, kNumCommands> cmd{};
    EXPECT_EQ(c.sample(rng, cmd), start);
    EXPECT_NEAR(cmd[kCmdVx], 0.0, 1.5 / 7 + 1e-9);      // within the middle vx bin
    EXPECT_GE(cmd[kCmdHeight], 0.25 - 1e-9);             // the [0.25, 0.30) height bin
    EXPECT_LT(cmd[kCmdHeight], 0.30 + 1e-9);
  }
}

TEST(CommandCurriculum, ThePlanarCellsAroundTheStartAreOpenAtTheStartPosture) {
  CommandCurriculum c;  // initial_planar_bins 1: 3 x 3 x 3 planar cells
  int open = 0;
  for (int i = 0; i < c.num_cells(); ++i) {
    if (c.weight(i) <= 0) continue;
    ++open;
    const auto k = c.coords(i);
    EXPECT_EQ(k[kCmdHeight], c.coords(c.cell_of({0, 0, 0, 0.28, 0}))[kCmdHeight]);
    EXPECT_LE(std::abs(k[kCmdVx] - 3), 1);
  }
  EXPECT_EQ(open, 27);
}

TEST(CommandCurriculum, MasteredPostureCellsDoNotDrownTheMovingCommands) {
  // the start's planar cell with every posture cell mastered, its planar neighbours barely open:
  // moving commands still come up about as often as the neighbours' share of the planar draw
  CurriculumConfig cfg;
  cfg.initial_planar_bins = 0;
  CommandCurriculum c(cfg);
  auto coords = c.coords(c.cell_of({0, 0, 0, 0.28, 0}));
  for (int h = 0; h < cfg.bins[kCmdHeight]; ++h) {
    for (int r = 0; r < cfg.bins[kCmdRoll]; ++r) {
      auto p = coords;
      p[kCmdHeight] = h, p[kCmdRoll] = r;
      c.set_weight(c.cell_at(p), 1.0);
    }
  }
  for (int d : {-1, 1}) {
    auto n = coords;
    n[kCmdVx] += d;
    c.set_weight(c.cell_at(n), 0.5);
  }
  Rng rng(3);
  int moving = 0;
  const int draws = 4000;
  for (int k = 0; k < draws; ++k) {
    std::array<double, kNumCommands> cmd{};
    moving += c.coords(c.sample(rng, cmd))[kCmdVx] != coords[kCmdVx];
  }
  EXPECT_NEAR(static_cast<double>(moving) / draws, 0.5, 0.04);  // (0.5 + 0.5) / (1 + 0.5 + 0.5); a 5-d draw gives 2 %
}

TEST(CommandCurriculum, TrackedCellsGainWeightAndOpenPostureNeighboursFirst) {
  CurriculumConfig cfg;
  cfg.posture_gate = 0.5;
  CommandCurriculum c(cfg);
  const int start = c.cell_of({0, 0, 0, 0.28, 0});
  auto coords = c.coords(start);
  auto edge = coords;  // a planar cell of the initial box: its outer neighbour is gated
  edge[kCmdVx] += 1;
  const int cell = c.cell_at(edge);
  c.update({cell}, {kBad});
  EXPECT_DOUBLE_EQ(c.weight(cell), cfg.weight_step);  // a failed period changes nothing
  c.update({cell}, {kGood});
  EXPECT_DOUBLE_EQ(c.weight(cell), 2 * cfg.weight_step);
  auto up_h = edge, up_vx = edge;
  up_h[kCmdHeight] += 1;
  up_vx[kCmdVx] += 1;
  EXPECT_DOUBLE_EQ(c.weight(c.cell_at(up_h)), cfg.weight_step);  // posture neighbour opened
  EXPECT_DOUBLE_EQ(c.weight(c.cell_at(up_vx)), 0.0);            // planar neighbour gated
}

TEST(CommandCurriculum, PlanarSpeedsOpenOnceThePostureIsMastered) {
  CurriculumConfig cfg;
  cfg.posture_gate = 0.1;
  cfg.initial_planar_bins = 0;
  CommandCurriculum c(cfg);
  const int start = c.cell_of({0, 0, 0, 0.28, 0});
  auto coords = c.coords(start);
  auto up_vx = coords;
  up_vx[kCmdVx] += 1;
  // master posture cells at the start's planar cell until the gate opens
  int mastered = 0;
  for (int h = 0; h < cfg.bins[kCmdHeight] && c.posture_mastery() < cfg.posture_gate; ++h) {
    for (int r = 0; r < cfg.bins[kCmdRoll] && c.posture_mastery() < cfg.posture_gate; ++r) {
      auto p = coords;
      p[kCmdHeight] = h, p[kCmdRoll] = r;
      c.set_weight(c.cell_at(p), 1.0);
      ++mastered;
    }
  }
  EXPECT_EQ(mastered, 6);  // ceil(0.1 * 54)
  EXPECT_DOUBLE_EQ(c.weight(c.cell_at(up_vx)), 0.0);
  c.update({start}, {kGood});
  EXPECT_DOUBLE_EQ(c.weight(c.cell_at(up_vx)), cfg.weight_step);
  const auto ranges = c.reached_ranges();
  EXPECT_NEAR(ranges[kCmdVx][1], -1.5 + 5 * (3.0 / 7), 1e-9);  // the upper edge of vx bin 4
}

TEST(CommandCurriculum, WeightsSaturateAndStateRoundTrips) {
  CommandCurriculum c;
  const int start = c.cell_of({0, 0, 0, 0.28, 0});
  for (int k = 0; k < 20; ++k) c.update({start}, {kGood});
  EXPECT_DOUBLE_EQ(c.weight(start), 1.0);
  CommandCurriculum d;
  d.load_state(c.save_state());
  for (int i = 0; i < c.num_cells(); ++i) ASSERT_EQ(c.weight(i), d.weight(i));
  EXPECT_THROW(d.load_state("short"), std::exception);
}

TEST(CommandCurriculum, CellOfClampsToTheGrid) {
  CommandCurriculum c;
  const auto lo = c.coords(c.cell_of({-9, -9, -9, -9, -9}));
  const auto hi = c.coords(c.cell_of({9, 9, 9, 9, 9}));
  for (int i = 0; i < kNumCommands; ++i) {
    EXPECT_EQ(lo[i], 0);
    EXPECT_EQ(hi[i], c.config().bins[i] - 1);
  }
}

}  // namespace
}  // namespace hipan
