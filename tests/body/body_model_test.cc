#include "hipan/body/body_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../test_worlds.h"
#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "../test_dirs.h"

namespace hipan {
namespace {

using testing::make_box;

struct Fixture {
  explicit Fixture(World w) : world(std::move(w)), maps(WorldMaps::build(world)), body(maps, shape) {}
  World world;
  WorldMaps maps;
  RobotShape shape;
  BodyWorld body;
};

// a response with no delay, a short lag, unit gain and no noise: ideal tracking
ResponseModel ideal() {
  ResponseModel m = ResponseModel::provisional();
  for (auto& ch : m.channels) {
    ch.accel = 1e9;
    for (auto& p : ch.points) p.delay = 0, p.tau = 0.01, p.gain = 1.0, p.noise = 0;
  }
  return m;
}

TEST(BodyModel, ConstantCommandInFreeSpaceGivesTheExpectedDisplacementAndYaw) {
  Fixture f(make_flat_world({10, 10}));
  BodyModel body(f.body, ideal());
  body.reset(3, 5, 0, f.shape.nominal());
  Rng rng(1);
  for (int i = 0; i < 20; ++i) EXPECT_FALSE(body.step({0.5, 0, 0, 0.3, 0}, rng));  // 2 s at 0.5 m/s
  EXPECT_NEAR(body.state().x, 4.0, 0.02);
  EXPECT_NEAR(body.state().y, 5.0, 1e-9);
  // a constant yaw rate: 0.5 rad/s for 2 s
  body.reset(5, 5, 0.2, f.shape.nominal());
  for (int i = 0; i < 20; ++i) body.step({0, 0, 0.5, 0.3, 0}, rng);
  EXPECT_NEAR(body.state().yaw, 1.2, 0.01);
  EXPECT_NEAR(body.state().x, 5.0, 1e-9);
  // a forward speed while turning traces an arc of radius v / w
  body.reset(5, 3, 0, f.shape.nominal());
  for (int i = 0; i < 10 * 2; ++i) body.step({0.5, 0, 0.5, 0.3, 0}, rng);
  const double th = body.state().yaw;  // ~1.0 rad
  EXPECT_NEAR(body.state().x, 5 + std::sin(th), 0.03);
  EXPECT_NEAR(body.state().y, 3 + (1 - std::cos(th)), 0.03);
}

TEST(BodyModel, DelayLagAndGainShapeTheResponse) {
  Fixture f(make_flat_world({10, 10}));
  ResponseModel m = ideal();
  m.channels[0].points = {{0.0, 0.2, 0.3, 0.8, 0.0}};
  BodyModel body(f.body, m);
  body.reset(2, 5, 0, f.shape.nominal());
  Rng rng(1);
  body.step({1.0, 0, 0, 0.3, 0}, rng);  // 0.1 s: still inside the 0.2 s delay
  EXPECT_NEAR(body.state().vx, 0.0, 1e-9);
  for (int i = 0; i < 40; ++i) body.step({1.0, 0, 0, 0.3, 0}, rng);
  EXPECT_NEAR(body.state().vx, 0.8, 0.01);  // the steady state is gain x command
}

TEST(BodyModel, AWallBlocksAndTheBodySlidesAlongIt) {
  World w = make_flat_world({10, 10});
  w.boxes.push_back(make_box(BoxKind::kWall, 6.0, 5.0, -0.05, 1.0, 0.05, 3.0));  // x = 6, along y
  Fixture f(std::move(w));
  BodyModel body(f.body, ideal());
  body.reset(4, 5, 0, f.shape.nominal());
  Rng rng(1);
  bool hit = false;
  for (int i = 0; i < 50; ++i) hit = body.step({0.6, 0, 0, 0.3, 0}, rng) || hit;
  EXPECT_TRUE(hit);
  EXPECT_LT(body.state().x + f.shape.config().half_length, 5.95 + 0.06);  // stopped at the wall's face
  EXPECT_GT(body.state().x, 5.3);
  // heading into the wall at 45 degrees slides along it
  body.reset(4.5, 4, kPi / 4, f.shape.nominal());
  for (int i = 0; i < 40; ++i) body.step({0.6, 0, 0, 0.3, 0}, rng);
  EXPECT_GT(body.state().y, 5.0);
  EXPECT_LT(body.state().x, 5.95);
}

TEST(BodyModel, ALowTablePassesACrouchedBodyAndStopsAStandingOne) {
  World w = make_flat_world({10, 10});
  // a table top from 0.28 m to 0.32 m: above a body crouched at h = 0.18 (top 0.24), below the
  // standing body's top (0.36)
  w.boxes.push_back(make_box(BoxKind::kTable, 6.0, 5.0, 0.28, 0.32, 0.5, 1.0));
  Fixture f(std::move(w));
  BodyModel body(f.body, ideal());
  Rng rng(1);
  body.reset(4, 5, 0, f.shape.nominal());
  bool hit = false;
  for (int i = 0; i < 60; ++i) hit = body.step({0.5, 0, 0, 0.30, 0}, rng) || hit;
  EXPECT_TRUE(hit);
  EXPECT_LT(body.state().x, 5.5 - 0.25);
  body.reset(4, 5, 0, {0.18, 0});
  hit = false;
  for (int i = 0; i < 60; ++i) hit = body.step({0.5, 0, 0, 0.18, 0}, rng) || hit;
  EXPECT_FALSE(hit);
  EXPECT_GT(body.state().x, 6.8);
  // standing up under the table is blocked: the body stays down
  body.reset(6, 5, 0, {0.18, 0});
  EXPECT_TRUE(body.step({0, 0, 0, 0.30, 0}, rng));
  EXPECT_LT(body.state().height, 0.25);
}

TEST(BodyModel, GroundFollowingAndNoiseAreSeeded) {
  World w = make_flat_world({10, 10});
  for (int iy = 0; iy < w.ground.ny; ++iy) {
    for (int ix = 0; ix < w.ground.nx; ++ix) w.ground.at(ix, iy) = static_cast<float>(0.005 * ix);  // a 5 % slope
  }
  Fixture f(std::move(w));
  BodyModel a(f.body, ResponseModel::provisional()), b(f.body, ResponseModel::provisional());
  a.reset(2, 5, 0, f.shape.nominal());
  b.reset(2, 5, 0, f.shape.nominal());
  Rng ra(7), rb(7);
  for (int i = 0; i < 30; ++i) a.step({0.5, 0, 0, 0.3, 0}, ra), b.step({0.5, 0, 0, 0.3, 0}, rb);
  EXPECT_EQ(a.state().x, b.state().x);
  EXPECT_EQ(a.state().y, b.state().y);
  EXPECT_NEAR(a.state().z - a.state().height, a.ground_at(a.state().x, a.state().y), 1e-9);
  EXPECT_GT(a.state().z, 0.3 + 0.005 * 20);  // it climbed
}

TEST(Response, InterpolatesAndRoundTripsItsFile) {
  ChannelResponse ch;
  ch.points = {{0.0, 0.1, 0.2, 1.0, 0.0}, {1.0, 0.3, 0.4, 0.8, 0.2}};
  const ResponsePoint mid = ch.at(-0.5);
  EXPECT_NEAR(mid.delay, 0.2, 1e-12);
  EXPECT_NEAR(mid.gain, 0.9, 1e-12);
  EXPECT_NEAR(ch.at(5).tau, 0.4, 1e-12);
  const ResponseModel m = ResponseModel::provisional();
  const testing::TempDir dir("response");
  const auto file = dir / "response.yaml";
  m.save(file);
  const ResponseModel r = ResponseModel::load(file);
  for (int k = 0; k < kNumCommands; ++k) {
    ASSERT_EQ(r.channels[k].points.size(), m.channels[k].points.size());
    EXPECT_DOUBLE_EQ(r.channels[k].points[1].tau, m.channels[k].points[1].tau);
  }
  write_file_atomic(file, "format: other\n");
  EXPECT_THROW(ResponseModel::load(file), std::exception);
  std::filesystem::remove(file);
}

// a 2 x 3 posture table: deviation rising as the body crouches and rolls, falls only when rolled
PostureTable small_table(double falls_per_s) {
  PostureTable t;
  t.heights = {0.15, 0.30};
  t.rolls = {-1.0, 0.0, 1.0};
  t.joint_deviation = {5.0, 3.0, 5.0,   // h 0.15
                       2.0, 0.0, 2.0};  // h 0.30
  t.fall_rate = {falls_per_s, falls_per_s, falls_per_s, falls_per_s, falls_per_s, falls_per_s};
  t.height_reach = {0.16, 0.33};
  t.roll_reach = {-0.8, 0.9};
  return t;
}

// m saved as dir/response.yaml
std::filesystem::path saved(const ResponseModel& m, const testing::TempDir& dir) {
  const auto file = dir / "response.yaml";
  m.save(file);
  return file;
}

// the response file's list `key` (the first after `from`) replaced by a shorter one is refused, naming it
void expect_short_list_refused(const std::filesystem::path& file, size_t from, const std::string& key,
                               const std::string& shorter) {
  std::string text = read_file(file);
  const size_t open = text.find("[", text.find(key + ":", from)), close = text.find("]", open);
  write_file_atomic(file, text.replace(open, close - open + 1, shorter));
  try {
    ResponseModel::load(file);
    FAIL() << "a short " << key << " was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

TEST(Response, ThePostureTableInterpolatesClampsAndRoundTrips) {
  const PostureTable t = small_table(0.5);
  EXPECT_DOUBLE_EQ(t.deviation(0.30, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(t.deviation(0.15, -1.0), 5.0);
  EXPECT_NEAR(t.deviation(0.225, 0.5), 0.5 * (4.0 + 1.0), 1e-12);  // the middle of four corners 3, 5, 0, 2
  EXPECT_DOUBLE_EQ(t.deviation(0.05, 2.0), 5.0);                   // clamped to the grid
  EXPECT_DOUBLE_EQ(t.falls_per_s(0.2, 0.3), 0.5);
  EXPECT_DOUBLE_EQ(PostureTable{}.deviation(0.2, 0.1), 0.0);        // none measured
  ResponseModel m = ResponseModel::provisional();
  m.posture = t;
  const testing::TempDir dir("posture");
  const auto file = saved(m, dir);
  const ResponseModel r = ResponseModel::load(file);
  EXPECT_EQ(r.posture.heights, t.heights);
  EXPECT_EQ(r.posture.joint_deviation, t.joint_deviation);
  EXPECT_EQ(r.posture.fall_rate, t.fall_rate);
  EXPECT_DOUBLE_EQ(r.posture.roll_reach[1], 0.9);
  // a table of the wrong size is refused by field
  expect_short_list_refused(file, 0, "joint_deviation", "[1, 2]");
}

// the hazard is a rate: over 400 seeded episodes of 5 s at 0.2 falls per second, the share that
// fell is 1 - exp(-1) = 0.63; with the hazard off, or no table, none falls
TEST(BodyModel, TheFallHazardStrikesAtItsMeasuredRate) {
  Fixture f(make_flat_world({10, 10}));
  ResponseModel m = ideal();
  m.posture = small_table(0.2);
  auto share = [&](const ResponseModel& model, bool on) {
    BodyConfig c;
    c.falls = on;
    int fell = 0;
    for (int e = 0; e < 400; ++e) {
      BodyModel body(f.body, model, c);
      body.reset(5, 5, 0, f.shape.nominal());
      Rng rng(static_cast<uint64_t>(e), 3);
      for (int i = 0; i < 50 && !body.fell(); ++i) body.step({0, 0, 0, 0.3, 0}, rng);
      fell += body.fell();
    }
    return fell / 400.0;
  };
  EXPECT_NEAR(share(m, true), 1 - std::exp(-1.0), 0.06);
  EXPECT_EQ(share(m, false), 0.0);
  EXPECT_EQ(share(ideal(), true), 0.0);
}

TEST(Response, TheRollRateHazardIsTheExcessOverItsBaselineAndRoundTrips) {
  RollRateHazard h;
  h.rates = {0.0, 2.0, 4.0};
  h.fall_rate = {0.1, 0.1, 0.5};
  EXPECT_DOUBLE_EQ(h.excess_falls_per_s(0.0), 0.0);   // the baseline is the posture table's business
  EXPECT_DOUBLE_EQ(h.excess_falls_per_s(1.5), 0.0);
  EXPECT_NEAR(h.excess_falls_per_s(-3.0), 0.2, 1e-12);  // |rate|, halfway from 0.1 to 0.5, less 0.1
  EXPECT_NEAR(h.excess_falls_per_s(20.0), 0.4, 1e-12);  // clamped at the fastest rate
  EXPECT_DOUBLE_EQ(RollRateHazard{}.excess_falls_per_s(5.0), 0.0);
  ResponseModel m = ResponseModel::provisional();
  m.roll_rate = h;
  const testing::TempDir dir("roll_rate");
  const auto file = saved(m, dir);
  const ResponseModel r = ResponseModel::load(file);
  EXPECT_EQ(r.roll_rate.rates, h.rates);
  EXPECT_EQ(r.roll_rate.fall_rate, h.fall_rate);
  EXPECT_TRUE(ResponseModel::provisional().roll_rate.empty());
  // one fall rate short is refused by field
  expect_short_list_refused(file, read_file(file).find("roll_rate:"), "fall_rate", "[0.1, 0.1]");
}

// flipping the roll command between -0.3 and +0.3 every step (6 rad/s) against holding it: with a
// roll-rate table that prices 6 rad/s at 0.5 falls per second above its baseline, 5 s of flipping
// fell in 1 - exp(-0.5 * 5) = 92 % of 200 episodes, holding as the posture table says (0 here)
TEST(BodyModel, FlippingTheRollFallsAtTheRollRateHazard) {
  Fixture f(make_flat_world({10, 10}));
  ResponseModel m = ideal();
  m.posture = small_table(0.0);
  m.roll_rate.rates = {0.0, 6.0};
  m.roll_rate.fall_rate = {0.05, 0.55};
  auto share = [&](bool flip) {
    int fell = 0;
    for (int e = 0; e < 200; ++e) {
      BodyModel body(f.body, m);
      body.reset(5, 5, 0, {0.3, -0.3});
      Rng rng(static_cast<uint64_t>(e), 5);
      for (int i = 0; i < 50 && !body.fell(); ++i) body.step({0, 0, 0, 0.3, flip && i % 2 == 0 ? 0.3 : -0.3}, rng);
      fell += body.fell();
    }
    return fell / 200.0;
  };
  EXPECT_NEAR(share(true), 1 - std::exp(-2.5), 0.06);
  EXPECT_EQ(share(false), 0.0);
}

// issue #45: the knock hazard's cell is the one holding the approach (speed, height); it round-trips
TEST(Response, TheKnockHazardLooksUpItsCellAndRoundTrips) {
  KnockHazard k;
  k.speeds = {0.0, 0.3};
  k.heights = {0.0, 0.25};
  k.fall_probability = {0.0, 0.01, 0.2, 0.05};  // by speed: slow (crouched, upright), fast (...)
  k.collisions = {50, 60, 70, 80};
  k.source = "test";
  EXPECT_DOUBLE_EQ(k.probability(0.1, 0.3), 0.01);
  EXPECT_DOUBLE_EQ(k.probability(0.5, 0.2), 0.2);
  EXPECT_DOUBLE_EQ(k.probability(2.0, 0.35), 0.05);
  EXPECT_DOUBLE_EQ(KnockHazard{}.probability(1.0, 0.3), 0.0);
  ResponseModel m = ResponseModel::provisional();
  m.knock = k;
  const testing::TempDir dir("knock");
  const auto file = saved(m, dir);
  const ResponseModel r = ResponseModel::load(file);
  EXPECT_EQ(r.knock.speeds, k.speeds);
  EXPECT_EQ(r.knock.fall_probability, k.fall_probability);
  EXPECT_EQ(r.knock.collisions, k.collisions);
  EXPECT_EQ(r.knock.source, "test");
  EXPECT_TRUE(ResponseModel::provisional().knock.empty());
  expect_short_list_refused(file, read_file(file).find("knock:"), "fall_probability", "[0, 0.01, 0.2]");
}

// walking into a wall at 0.6 m/s under a knock hazard of 0.5 for approaches of 0.3 m/s and more:
// half of 200 episodes fall at the collision's onset, by a knock; at 0.2 m/s (the 0 cell) none do,
// and a body pressed against the wall is not knocked again at every step
TEST(BodyModel, ACollisionsOnsetFellsAtTheKnockHazard) {
  World w = make_flat_world({10, 10});
  w.boxes.push_back(make_box(BoxKind::kWall, 6.0, 5.0, -0.05, 1.0, 0.05, 3.0));
  Fixture f(std::move(w));
  ResponseModel m = ideal();
  m.knock.speeds = {0.0, 0.3};
  m.knock.heights = {0.0};
  m.knock.fall_probability = {0.0, 0.5};
  auto share = [&](double speed) {
    int fell = 0, knocked = 0;
    for (int e = 0; e < 200; ++e) {
      BodyModel body(f.body, m);
      body.reset(5.0, 5, 0, f.shape.nominal());
      Rng rng(static_cast<uint64_t>(e), 9);
      for (int i = 0; i < 60 && !body.fell(); ++i) body.step({speed, 0, 0, 0.3, 0}, rng);
      fell += body.fell(), knocked += body.knocked();
    }
    EXPECT_EQ(fell, knocked);
    return fell / 200.0;
  };
  EXPECT_NEAR(share(0.6), 0.5, 0.1);  // one onset an episode: 60 steps pressed on would fell nearly all
  EXPECT_EQ(share(0.2), 0.0);
  BodyConfig off;
  off.falls = false;
  BodyModel calm(f.body, m, off);
  calm.reset(5.0, 5, 0, f.shape.nominal());
  Rng rng(1);
  for (int i = 0; i < 30; ++i) calm.step({0.6, 0, 0, 0.3, 0}, rng);
  EXPECT_FALSE(calm.fell());
}

// on a ramp rising along +x by 0.2 m per metre, a body facing uphill pitches nose up by atan(0.2)
// (negative in the xyz convention), one facing across it not at all
TEST(BodyModel, PitchFollowsTheGroundsSlope) {
  World w = make_flat_world({10, 10}, 0.1);
  for (int iy = 0; iy < w.ground.ny; ++iy) {
    for (int ix = 0; ix < w.ground.nx; ++ix) w.ground.heights[static_cast<size_t>(iy) * w.ground.nx + ix] = 0.02f * ix;
  }
  Fixture f(std::move(w));
  BodyModel body(f.body, ideal());
  body.reset(5, 5, 0, f.shape.nominal());
  EXPECT_NEAR(body.state().pitch, -std::atan(0.2), 0.03);
  body.reset(5, 5, kPi / 2, f.shape.nominal());
  EXPECT_NEAR(body.state().pitch, 0.0, 1e-9);
  body.reset(5, 5, kPi, f.shape.nominal());
  Rng rng(1);
  body.step({0.3, 0, 0, 0.3, 0}, rng);
  EXPECT_NEAR(body.state().pitch, std::atan(0.2), 0.03);  // facing downhill: nose down
}

// one source for the posture reach (issue #17): the shape the planner and the body tier use takes
// its limits from the measured table, and a body commanded below its reach stops at the reach
TEST(Response, TheRobotShapeTakesItsReachFromTheCalibration) {
  const PostureTable t = small_table(0.0);
  const RobotShapeConfig s = reach_shape(t);
  EXPECT_DOUBLE_EQ(s.height_limits[0], 0.16);
  EXPECT_DOUBLE_EQ(s.height_limits[1], 0.33);
  EXPECT_DOUBLE_EQ(s.max_roll, 0.8);  // the smaller side of [-0.8, 0.9]
  const RobotShapeConfig base;
  EXPECT_EQ(reach_shape(PostureTable{}).height_limits, base.height_limits);  // nothing measured
  PostureTable wide = t;
  wide.height_reach = {0.05, 0.50}, wide.roll_reach = {-1.5, 1.5};  // beyond the command ranges
  EXPECT_EQ(reach_shape(wide).height_limits, base.height_limits);
  EXPECT_DOUBLE_EQ(reach_shape(wide).max_roll, base.max_roll);
  PostureTable low = t;
  low.height_reach = {0.12, 0.25};  // never stands at its nominal height
  EXPECT_THROW(reach_shape(low), Error);
  // the shipped calibration's shape: what the benchmark tasks and the body tier use
  const ResponseModel shipped = default_response();
  if (!shipped.posture.empty()) {
    const RobotShapeConfig r = reach_shape(shipped.posture);
    EXPECT_GT(r.height_limits[0], base.height_limits[0]);
    EXPECT_LE(r.max_roll, base.max_roll);
  }
  // the body tier with that shape crouches only to its reach
  World w = make_flat_world({10, 10});
  const WorldMaps maps = WorldMaps::build(w);
  const RobotShape shape(s);
  const BodyWorld world(maps, shape);
  BodyModel body(world, ideal());
  body.reset(5, 5, 0, shape.nominal());
  Rng rng(2);
  for (int i = 0; i < 30; ++i) body.step({0, 0, 0, 0.10, 0}, rng);
  EXPECT_NEAR(body.state().height, 0.16, 1e-9);
}

}  // namespace
}  // namespace hipan
