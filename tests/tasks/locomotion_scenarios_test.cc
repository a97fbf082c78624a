#include "hipan/tasks/locomotion_scenarios.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/robot/robot_shape.h"
#include "../test_dirs.h"

namespace hipan {
namespace {

const Box& box_of(const World& w, BoxKind kind) {
  for (const Box& b : w.boxes) {
    if (b.kind == kind) return b;
  }
  throw std::runtime_error("no such box");
}

// the config's distances are where the cases put the body: its front before the wall, its side
// beside it, the bar's underside above the ground
TEST(Scenarios, TheCasesStartWhereTheConfigSays) {
  ScenarioConfig c = ScenarioConfig::load_default();
  const World w = scenario_world(c);
  const std::vector<ScenarioCase> cases = scenario_cases(c);
  ASSERT_EQ(cases.size(), c.wall_angles.size() + 3);
  const RobotShapeConfig body;
  const Box& wall = box_of(w, BoxKind::kWall);
  const Box& bar = box_of(w, BoxKind::kFloating);
  const double face = wall.center.x() - wall.half_extents.x();
  EXPECT_NEAR(face - (cases[0].start.x() + body.half_length), c.wall_distance, 1e-9);
  for (size_t k = 0; k < c.wall_angles.size(); ++k) EXPECT_NEAR(cases[k].yaw, c.wall_angles[k] * kPi / 180, 1e-12);
  const ScenarioCase& brush = cases[c.wall_angles.size()];
  EXPECT_EQ(brush.name, "brush");
  EXPECT_NEAR(face - (brush.start.x() + body.half_width), c.brush_clearance, 1e-9);
  EXPECT_NEAR(brush.yaw, kPi / 2, 1e-12);  // along the wall (on its right, +x)
  // steered onto the line that puts its side `press` into the wall
  EXPECT_NEAR(brush.line_point.x() + body.half_width - face, c.brush_press, 1e-9);
  const ScenarioCase& b = cases.back();
  EXPECT_NEAR(bar.bottom(), c.bar_underside, 1e-9);
  EXPECT_NEAR(bar.center.x() - bar.half_extents.x() - (b.start.x() + body.half_length), c.bar_distance, 1e-9);
  EXPECT_NEAR(b.command[3], c.bar_height_command, 1e-12);
  EXPECT_TRUE(b.has_pass);
  // the wall is in every case's way along the walk: its span covers the brush's 4 m and more
  EXPECT_GT(wall.center.y() + wall.half_extents.y(), brush.start.y() + c.speed * c.seconds);
  // the control walks clear of both: beyond their ends (with a body's width to spare)
  const ScenarioCase& open = cases[c.wall_angles.size() + 1];
  EXPECT_EQ(open.name, "open ground");
  for (const Box* b : {&wall, &bar}) EXPECT_GT(open.start.y() - body.half_width, b->center.y() + b->half_extents.y());
}

// the steering: on the line and on its heading, no turn; left of it, a right turn (and the other
// way); bounded by max_turn; the heading error wrapped, so a yaw of 2 pi is the line's own
TEST(Scenarios, TheSteeringTurnsTowardsTheLineAndIsBounded) {
  ScenarioConfig c;
  ScenarioCase k;
  k.yaw = kPi / 2;  // along +y
  k.line_point = {10, 0};
  EXPECT_NEAR(scenario_steering(k, c, {10, 3}, kPi / 2), 0.0, 1e-12);
  EXPECT_NEAR(scenario_steering(k, c, {10, 3}, kPi / 2 + 2 * kPi), 0.0, 1e-9);
  EXPECT_LT(scenario_steering(k, c, {9.9, 3}, kPi / 2), 0.0);  // left of it (-x when heading +y): turn right
  EXPECT_GT(scenario_steering(k, c, {10.1, 3}, kPi / 2), 0.0);
  EXPECT_NEAR(scenario_steering(k, c, {10, 3}, 0.0), c.max_turn, 1e-12);  // 90 deg off: the bound
  EXPECT_NEAR(std::abs(scenario_steering(k, c, {10, 3}, kPi / 2 + 0.1)), c.heading_gain * 0.1, 1e-9);
  // a standing error grows the integral term until the turn takes it out, never past max_turn
  double integral = 0, first = 0, last = 0;
  for (int s = 0; s < 200; ++s) {
    last = scenario_steering(k, c, {10, 3}, kPi / 2 + 0.05, 0.02, &integral);
    if (s == 0) first = last;
  }
  EXPECT_LT(last, first);  // further right than the proportional term alone
  EXPECT_GE(last, -c.max_turn);
}

TEST(Scenarios, TheConfigRefusesBadFieldsByName) {
  try {
    ScenarioConfig::from_config(ConfigReader::parse("wall:\n  angles: [0, 95]\n", "s.yaml"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("angles"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ScenarioConfig::from_config(ConfigReader::parse("robots: 0\n", "s.yaml")), Error);
  EXPECT_THROW(ScenarioConfig::from_config(ConfigReader::parse("brush:\n  press: -0.1\n", "s.yaml")), Error);
  EXPECT_THROW(ScenarioConfig::from_config(ConfigReader::parse("bar:\n  depth: -1\n", "s.yaml")), Error);
}

// the shipped low-level student walks each case: it reaches the wall head-on, and with the bar
// raised out of reach it walks past where the bar would be without touching anything there; the
// falls are each explained by a cause
TEST(Scenarios, TheShippedWalkerMeetsTheWallAndPassesARaisedBar) {
  const PolicyFile policy = PolicyFile::load(repository_dir() / "models" / "lowlevel" / "student.safetensors");
  ScenarioConfig c = ScenarioConfig::load_default();
  c.robots = 3;
  c.seconds = 6.0;
  c.wall_angles = {0.0};
  c.bar_underside = 1.2;                // far over the trunk: nothing to touch
  c.bar_height_command = 0.28;          // the stance height
  const std::vector<ScenarioResult> rs = evaluate_scenarios(policy, c, "none", 7);
  ASSERT_EQ(rs.size(), 4u);
  EXPECT_EQ(rs[0].name, "wall 0 deg");
  EXPECT_GT(rs[0].contact_episodes, 0.5);  // 1 m at 0.5 m/s: it gets there
  EXPECT_LT(rs[0].walked_m, c.wall_distance + 0.3);  // and does not pass through it
  EXPECT_EQ(rs[2].name, "open ground");
  EXPECT_EQ(rs[2].contact_episodes, 0.0);
  EXPECT_GT(rs[2].walked_m, 1.5);  // it walks (the shipped v7 at ~0.4 m/s of 0.5)
  EXPECT_EQ(rs[3].name, "bar");
  EXPECT_EQ(rs[3].contact_episodes, 0.0);
  EXPECT_GE(rs[3].passed, 2.0 / 3);
  for (const ScenarioResult& r : rs) {
    int causes = 0;
    for (int k = 1; k < kNumFallCauses; ++k) causes += r.causes[k];
    EXPECT_EQ(causes, r.falls) << r.name;
    EXPECT_EQ(r.causes[0], 0) << r.name;
  }
  EXPECT_NE(scenario_table(rs).find("| wall 0 deg | 3 |"), std::string::npos) << scenario_table(rs);
}

}  // namespace
}  // namespace hipan
