// issue #44's diagnostics: SR by the detour a task needs, time-outs by what they did, and
// privileged sub-goals along the planner's path that turn a greedy walker's dead end into an arrival.
#include "hipan/eval/diagnostics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../test_worlds.h"
#include "hipan/core/error.h"
#include "hipan/eval/benchmark.h"
#include "hipan/eval/evaluation.h"

namespace hipan {
namespace {

std::vector<TrajectorySample> samples(const std::function<Vec2(double)>& at, double seconds) {
  std::vector<TrajectorySample> out;
  for (double t = 0; t <= seconds + 1e-9; t += 0.2) {
    const Vec2 p = at(t);
    TrajectorySample s;
    s.t = static_cast<float>(t), s.x = static_cast<float>(p.x()), s.y = static_cast<float>(p.y());
    out.push_back(s);
  }
  return out;
}

TEST(Diagnostics, TimeOutsAreCirclingPinnedOrWandering) {
  // walks 8 m, then loops a 1 m circle for the rest of the time
  const auto loops = samples([](double t) {
    return t < 20 ? Vec2{0.4 * t, 0} : Vec2{8 + std::cos(0.5 * (t - 20)), std::sin(0.5 * (t - 20))};
  }, 60);
  EXPECT_EQ(classify_timeout(loops), TimeoutKind::kCircling);
  // stuck: a few centimetres of jitter against a wall
  const auto stuck = samples([](double t) { return Vec2{t < 10 ? 0.3 * t : 3 + 0.02 * std::sin(t), 0}; }, 60);
  EXPECT_EQ(classify_timeout(stuck), TimeoutKind::kPinned);
  // still going somewhere at the end
  const auto wanders = samples([](double t) { return Vec2{0.3 * t, 0.1 * t}; }, 60);
  EXPECT_EQ(classify_timeout(wanders), TimeoutKind::kWandering);
  EXPECT_EQ(timeout_kind_from_name(timeout_kind_name(TimeoutKind::kPinned)), TimeoutKind::kPinned);
}

TEST(Diagnostics, SrIsSplitByTheDetourATaskNeeds) {
  EXPECT_EQ(detour_bucket(1.0), 0);
  EXPECT_EQ(detour_bucket(1.1), 1);
  EXPECT_EQ(detour_bucket(1.45), 2);
  EXPECT_EQ(detour_bucket(1.99), 3);
  EXPECT_EQ(detour_bucket(3.0), 4);
  std::vector<EpisodeRecord> eps;
  auto add = [&](double ratio, bool ok, TimeoutKind kind = TimeoutKind::kNone) {
    EpisodeRecord e;
    e.method = "m", e.family = "f", e.straight_m = 10, e.shortest_path_m = 10 * ratio, e.success = ok;
    e.timeout = !ok, e.timeout_kind = kind;
    eps.push_back(e);
  };
  add(1.05, true), add(1.05, true), add(1.05, false, TimeoutKind::kCircling), add(1.05, true);
  add(1.8, false, TimeoutKind::kPinned), add(1.8, true);
  const nlohmann::json j = diagnostics_json(eps)["m (body)"]["all"];
  EXPECT_EQ(j["sr_by_detour"]["<1.1"]["episodes"], 4);
  EXPECT_DOUBLE_EQ(j["sr_by_detour"]["<1.1"]["sr"].get<double>(), 75.0);
  EXPECT_DOUBLE_EQ(j["sr_by_detour"]["1.6-2"]["sr"].get<double>(), 50.0);
  EXPECT_EQ(j["sr_by_detour"][">2"]["episodes"], 0);
  EXPECT_NEAR(j["timeouts_percent"]["circling"].get<double>(), 100.0 / 6, 1e-9);
  const std::string md = diagnostics_table(eps);
  EXPECT_NE(md.find("75.0 (4)"), std::string::npos) << md;
  EXPECT_EQ(j["falls_percent"].size(), 0u);
  EXPECT_NE(md.find("| – |"), std::string::npos) << md;
}

// falls are split by why the tier ended them (the physics tier's FallCause, the body tier's hazard);
// a record read from a file older than the causes counts as "unknown"
TEST(Diagnostics, FallsAreSplitByTheirCause) {
  std::vector<EpisodeRecord> eps(10);
  for (auto& e : eps) e.method = "m", e.family = "f", e.tier = "physics", e.straight_m = 10, e.shortest_path_m = 10;
  eps[0].fell = eps[1].fell = eps[2].fell = true;
  eps[0].fall_cause = eps[1].fall_cause = "trunk_contact";
  eps[2].fall_cause = "roll";
  eps[3].fell = true;  // from before the causes
  const nlohmann::json j = diagnostics_json(eps)["m (physics)"]["all"];
  EXPECT_DOUBLE_EQ(j["falls_percent"]["trunk_contact"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(j["falls_percent"]["roll"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(j["falls_percent"]["unknown"].get<double>(), 10.0);
  const std::string md = diagnostics_table(eps);
  EXPECT_NE(md.find("trunk_contact 20.0, roll 10.0, unknown 10.0"), std::string::npos) << md;
}

// issue #45: the knock hazard is the share of collisions a fall followed within the window, by the
// collision's approach; a fall is put down to the last collision before it, a late one to none
TEST(Diagnostics, TheKnockHazardIsTheShareOfCollisionsAFallFollowed) {
  std::vector<EpisodeRecord> eps(40);
  for (size_t i = 0; i < eps.size(); ++i) {
    EpisodeRecord& e = eps[i];
    e.method = "m", e.family = "f", e.tier = "physics";
    e.collision_log.push_back({1.0f, 0.4f, 0.28f, 0.0f, 0.3f});  // fast and upright
    e.collision_log.push_back({3.0f, 0.1f, 0.28f, 0.0f, 0.1f});  // slow and upright
    e.time_s = 30;
    if (i < 10) e.fell = true, e.time_s = 3.5;  // after the slow one: its fall
    if (i >= 10 && i < 14) e.fell = true, e.time_s = 9.0;  // long after both: no knock's
  }
  EpisodeRecord body = eps[0];
  body.tier = "body";  // another tier's collisions are left out
  eps.push_back(body);
  KnockHazard grid;
  grid.speeds = {0.0, 0.3};
  grid.heights = {0.0, 0.22};
  grid.window = 1.0;
  const KnockHazard k = measure_knock_hazard(eps, grid, 20);
  EXPECT_EQ(k.collisions, (std::vector<int>{0, 40, 0, 40}));
  EXPECT_DOUBLE_EQ(k.probability(0.1, 0.28), 10.0 / 40);
  EXPECT_DOUBLE_EQ(k.probability(0.4, 0.28), 0.0);
  // the empty crouched cells take their row's share
  EXPECT_DOUBLE_EQ(k.probability(0.1, 0.15), 10.0 / 40);
  EXPECT_DOUBLE_EQ(k.probability(0.4, 0.15), 0.0);
  EXPECT_NE(knock_hazard_table(k).find("25.0 % (40)"), std::string::npos) << knock_hazard_table(k);
  EXPECT_THROW(measure_knock_hazard({body}, grid), Error);
}

// walks straight at the goal it is given, turning towards it: no way-finding of its own
class GreedyNavigator : public Navigator {
 public:
  std::string name() const override { return "greedy"; }
  NavNeeds needs() const override { return {}; }
  void reset(const EpisodeStart&) override {}
  Command act(const NavObservation& o) override {
    const double heading = std::atan2(o.goal_body.y(), o.goal_body.x());
    return {std::abs(heading) < 0.5 ? 0.5 : 0.0, 0, std::clamp(2.0 * heading, -1.0, 1.0), 0.30, 0};
  }
};

TEST(Diagnostics, SubGoalsAlongThePlannersPathSeparateSkillFromWayFinding) {
  // across the wall of the walled world: the straight line is blocked, the way round is at the top
  World w = testing::walled_world();
  TaskSet ts;
  ts.world_family = w.family, ts.world_seed = w.seed;
  NavTask t;
  t.band = {2, 10};
  t.start = {2.5, 2.0, 0.0};
  t.goal = {5.5, 2.0, 0.0};
  t.shortest_path_m = 12.0;
  ts.tasks.push_back(t);
  EvalConfig config = EvalConfig::load_default();
  config.body.noise = false;
  config.body.falls = false;
  auto world = NavWorld::from(std::move(w), ts, config.planner());
  GreedyNavigator nav;
  const EpisodeRecord alone = run_episode(*world, nav, world->tasks.tasks[0], 0, config);
  EXPECT_FALSE(alone.success);  // pinned against the wall
  EXPECT_EQ(alone.timeout_kind, TimeoutKind::kPinned);
  config.guide_every = 0.5;
  config.guide_radius = 0.3;  // a wide radius lets a greedy walker cut the corner at the wall's end
  const EpisodeRecord guided = run_episode(*world, nav, world->tasks.tasks[0], 0, config);
  EXPECT_TRUE(guided.success) << "ends at " << guided.trajectory.back().x << ", " << guided.trajectory.back().y;
  EXPECT_EQ(guided.method, "greedy+guide0.5");
  const std::vector<Vec2> g = guide_subgoals(*world->planner, world->tasks.tasks[0], 1.5);
  ASSERT_GT(g.size(), 3u);
  EXPECT_LT((g.back() - Vec2{5.5, 2.0}).norm(), 1e-9);
  for (const Vec2& p : g) EXPECT_FALSE(p.y() < 6.0 && std::abs(p.x() - 4.0) < 0.15) << p.transpose();
}

TEST(ShardedBenchmark, EpisodesCrossRanksWholeAndMalformedBytesAreRefused) {
  // issue #47: rank r's share of the records, as bytes, lands in the same slots of rank 0's
  std::vector<EpisodeRecord> records(5);
  for (int i = 0; i < 5; ++i) {
    EpisodeRecord& e = records[i];
    e.method = "hipan", e.family = i % 2 ? "room" : "complex-2", e.tier = "physics";
    e.world_seed = 262626 + i, e.run_seed = 7, e.task_id = 10 * i, e.band_lo = 2, e.band_hi = 10;
    e.success = i == 3, e.timeout = i == 1, e.fell = i == 4, e.time_s = 12.5 + i, e.path_length_m = 1.0 / 3 + i;
    e.shortest_path_m = std::nextafter(4.0, 5.0), e.spl = 0.1 * i, e.straight_m = 3.25;
    e.timeout_kind = i == 1 ? TimeoutKind::kCircling : TimeoutKind::kNone, e.collisions = i;
    for (int k = 0; k < i; ++k) {
      TrajectorySample s;
      s.t = 0.1f * k, s.x = 1.5f + k, s.y = -2.0f, s.yaw = 0.25f, s.height = 0.3f, s.roll = 0.01f;
      s.collision = k % 2, s.has_joints = k == 1, s.pitch = 0.02f, s.joints[11] = 0.7f;
      e.trajectory.push_back(s);
    }
  }
  const std::string bytes = encode_episodes(records, {1, 3, 4});
  std::vector<EpisodeRecord> gathered(5);
  decode_episodes(bytes, gathered);
  for (int i : {1, 3, 4}) {
    const EpisodeRecord &a = records[i], &b = gathered[i];
    EXPECT_EQ(a.method, b.method);
    EXPECT_EQ(a.family, b.family);
    EXPECT_EQ(a.tier, b.tier);
    EXPECT_EQ(a.world_seed, b.world_seed);
    EXPECT_EQ(a.task_id, b.task_id);
    EXPECT_EQ(a.success, b.success);
    EXPECT_EQ(a.fell, b.fell);
    EXPECT_EQ(a.path_length_m, b.path_length_m);
    EXPECT_EQ(a.shortest_path_m, b.shortest_path_m);
    EXPECT_EQ(a.timeout_kind, b.timeout_kind);
    ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
    for (size_t k = 0; k < a.trajectory.size(); ++k) {
      EXPECT_EQ(a.trajectory[k].x, b.trajectory[k].x);
      EXPECT_EQ(a.trajectory[k].has_joints, b.trajectory[k].has_joints);
      EXPECT_EQ(a.trajectory[k].joints, b.trajectory[k].joints);
    }
  }
  EXPECT_TRUE(gathered[0].method.empty());  // not this rank's
  EXPECT_THROW(decode_episodes(bytes.substr(0, bytes.size() - 3), gathered), Error);
  EXPECT_THROW(decode_episodes(bytes + "x", gathered), Error);
  std::vector<EpisodeRecord> fewer(2);
  EXPECT_THROW(decode_episodes(bytes, fewer), Error);  // a job this run does not have
}

}  // namespace
}  // namespace hipan
