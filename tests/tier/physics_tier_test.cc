#include "hipan/tier/physics_tier.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "../test_dirs.h"
#include "../test_worlds.h"
#include "hipan/core/error.h"
#include "hipan/core/parallel.h"
#include "hipan/eval/diagnostics.h"
#include "hipan/eval/evaluation.h"
#include "hipan/nav/navigator.h"
#include "hipan/robot/obs_layout.h"
#include "hipan/robot/robot_spec.h"
#include "hipan/tasks/navigation.h"

namespace hipan {
namespace {

// a flat 10 x 6 m world with tasks along its middle: start at x = 2, goals 3 m ahead (and one
// that needs a turn)
std::unique_ptr<NavWorld> flat_world(int tasks = 1) {
  World w = make_flat_world({10, 6});
  w.family = "flat";
  w.seed = 3;
  TaskSet ts;
  ts.world_family = "flat", ts.world_seed = 3;
  for (int i = 0; i < tasks; ++i) {
    NavTask t;
    t.id = i;
    t.band = {2, 10};
    t.start = {2.0, 3.0 + 0.3 * i, 0.0};
    t.goal = {5.0, 3.0 - 0.3 * i, 0.0};
    t.shortest_path_m = std::hypot(t.goal.x() - t.start.x(), t.goal.y() - t.start.y());
    ts.tasks.push_back(t);
  }
  return NavWorld::from(std::move(w), std::move(ts), PlannerConfig{});
}

EvalConfig physics_config() {
  EvalConfig c = EvalConfig::load_default();
  c.tier = "physics";
  return c;
}

std::unique_ptr<Navigator> oracle(const NavWorld& w) {
  NavContext ctx;
  ctx.planner = w.planner.get();
  ctx.nominal = w.planner->shape().nominal();
  return make_navigator("oracle", ctx);
}

TEST(PhysicsTier, AnOracleEpisodeOnFlatGroundReachesAGoal3mAhead) {
  auto w = flat_world();
  const EvalConfig config = physics_config();
  w->ensure_physics(config.physics);
  auto nav = oracle(*w);
  const EpisodeRecord r = run_episode(*w, *nav, w->tasks.tasks[0], 0, config);
  std::printf("[ result ] physics tier, oracle, 3 m on flat ground: %s in %.1f s, path %.2f m, %d collisions\n",
              outcome_name(r.outcome()), r.time_s, r.path_length_m, r.collisions);
  EXPECT_EQ(r.tier, "physics");
  EXPECT_TRUE(r.success) << outcome_name(r.outcome());
  EXPECT_EQ(r.outcome(), Outcome::kReached);
  EXPECT_GT(r.path_length_m, 2.7);
  EXPECT_LT(r.time_s, 30.0);
  EXPECT_GT(r.trajectory.size(), 3u);
}

// with the joints recorded (the viewer's legs, issue #22): every step sampled, its pitch and the
// 12 joint positions within the joint range; written and read back through trajectories/
TEST(PhysicsTier, RecordedJointsGoThroughTheTrajectoriesFile) {
  auto w = flat_world();
  EvalConfig config = physics_config();
  config.record_joints = true;
  w->ensure_physics(config.physics);
  auto nav = oracle(*w);
  const EpisodeRecord r = run_episode(*w, *nav, w->tasks.tasks[0], 0, config);
  ASSERT_GT(r.trajectory.size(), 10u);
  // every 10 hz step is kept
  EXPECT_NEAR(r.trajectory[2].t - r.trajectory[1].t, 0.1, 1e-4);
  const RobotSpec& spec = RobotSpec::go1();
  for (const TrajectorySample& s : r.trajectory) {
    ASSERT_TRUE(s.has_joints);
    for (int j = 0; j < kNumJoints; ++j) {
      EXPECT_GE(s.joints[j], spec.q_min[j] - 0.05) << j;
      EXPECT_LE(s.joints[j], spec.q_max[j] + 0.05) << j;
    }
  }
  // the legs move while it walks
  double moved = 0;
  for (size_t k = 1; k < r.trajectory.size(); ++k) moved += std::abs(r.trajectory[k].joints[1] - r.trajectory[k - 1].joints[1]);
  EXPECT_GT(moved, 0.5);
  const testing::TempDir dir("joints");
  EpisodeRecord body = r;  // a second method without joints shares the file
  body.method = "oracle-body";
  for (auto& s : body.trajectory) s.has_joints = false;
  write_evaluation({r, body}, dir, "test");
  const auto back = read_trajectory(dir, "flat", 0, 0, "oracle");
  ASSERT_EQ(back.size(), r.trajectory.size());
  for (size_t k = 0; k < back.size(); k += 7) {
    EXPECT_TRUE(back[k].has_joints);
    EXPECT_NEAR(back[k].pitch, r.trajectory[k].pitch, 1e-3);
    for (int j = 0; j < kNumJoints; ++j) EXPECT_NEAR(back[k].joints[j], r.trajectory[k].joints[j], 1e-3);
  }
  const auto plain = read_trajectory(dir, "flat", 0, 0, "oracle-body");
  ASSERT_EQ(plain.size(), r.trajectory.size());
  EXPECT_FALSE(plain[0].has_joints);
  EXPECT_NEAR(plain.back().x, r.trajectory.back().x, 1e-3);
}

// the tier's state after a reset: standing at the start, at the commanded posture, at rest
TEST(PhysicsTier, StartsStandingAtRestWhereAsked) {
  auto w = flat_world();
  const EvalConfig config = physics_config();
  w->ensure_physics(config.physics);
  PhysicsTier tier(*w->physics);
  EXPECT_EQ(tier.name(), "physics");
  EXPECT_NEAR(tier.dt(), 0.1, 1e-12);
  tier.reset(2.0, 3.0, 0.5, {0.30, 0.0}, 7);
  const TierState& s = tier.state();
  EXPECT_NEAR(s.x, 2.0, 0.1);
  EXPECT_NEAR(s.y, 3.0, 0.1);
  // the v7 student creeps round to the left while it stands (~0.2 rad/s, models/lowlevel/README.md)
  EXPECT_NEAR(std::remainder(s.yaw - 0.5, 2 * kPi), 0.0, 0.25);
  EXPECT_NEAR(s.height, 0.29, 0.04);
  EXPECT_LT(std::hypot(s.vx, s.vy), 0.2);
  EXPECT_LT(std::abs(s.roll) + std::abs(s.pitch), 0.1);
}

TEST(PhysicsTier, EachStepReportsTheRealJointsDeviationFromTheirNominal) {
  // SPEC §5's r8 from the joints on the physics tier (issue #46): the mean ||q - q0||^2 over the
  // step, small standing at the nominal height and larger crouched, as the calibration's table has it
  auto w = flat_world();
  const EvalConfig config = physics_config();
  w->ensure_physics(config.physics);
  PhysicsTier tier(*w->physics);
  tier.reset(2.0, 3.0, 0.0, {0.28, 0.0}, 7);
  auto mean_deviation = [&](double h) {
    double sum = 0;
    for (int k = 0; k < 20; ++k) {
      const TierStep ts = tier.step({0, 0, 0, h, 0});
      EXPECT_FALSE(ts.fell);
      EXPECT_TRUE(std::isfinite(ts.joint_deviation_sq));
      EXPECT_GE(ts.joint_deviation_sq, 0.0);
      if (k >= 10) sum += ts.joint_deviation_sq / 10;  // after 1 s of settling
    }
    return sum;
  };
  const double tall = mean_deviation(0.28), crouched = mean_deviation(0.16);
  // the v7 student standing: 1.14 at 0.28 m, 3.30 at 0.16 (its table, walking at random speeds:
  // 0.74 and 2.42)
  EXPECT_LT(tall, 2.0);
  EXPECT_GT(crouched, tall + 1.0);
  EXPECT_TRUE(std::isnan(TierStep{}.joint_deviation_sq));  // a tier without joints says so
}

TEST(PhysicsTier, AStepInABatchIsTheStepAlone) {
  // issue #46: the low-level student batched over robots; each robot's physics as its own step()'s
  // up to the matrix product's float rounding, its fall and its joints' deviation included
  auto w = flat_world(3);
  const EvalConfig config = physics_config();
  w->ensure_physics(config.physics);
  std::vector<std::unique_ptr<PhysicsTier>> alone, batched;
  std::vector<PhysicsTier*> tiers;
  for (int i = 0; i < 3; ++i) {
    for (auto* v : {&alone, &batched}) {
      v->push_back(std::make_unique<PhysicsTier>(*w->physics));
      v->back()->reset(2.0, 2.0 + i, 0.3 * i, {0.28, 0.0}, 11 + i);
    }
    tiers.push_back(batched.back().get());
  }
  const std::vector<Command> commands{{0.5, 0, 0, 0.28, 0}, {0.2, 0, 0.5, 0.22, 0.1}, {0, 0, 0, 0.28, 0}};
  for (int t = 0; t < 10; ++t) {
    const std::vector<TierStep> got = PhysicsTier::step_batch(tiers, commands, 2);  // batches of 2 and 1
    ASSERT_EQ(got.size(), 3u);
    for (int i = 0; i < 3; ++i) {
      const TierStep want = alone[i]->step(commands[i]);
      EXPECT_EQ(got[i].fell, want.fell);
      EXPECT_NEAR(got[i].joint_deviation_sq, want.joint_deviation_sq, 1e-3);
      const TierState &a = batched[i]->state(), &b = alone[i]->state();
      EXPECT_NEAR(a.x, b.x, 1e-3) << "robot " << i << " step " << t;
      EXPECT_NEAR(a.y, b.y, 1e-3);
      EXPECT_NEAR(a.yaw, b.yaw, 1e-3);
      EXPECT_NEAR(a.height, b.height, 1e-3);
    }
  }
  EXPECT_GT(batched[0]->state().x, 2.3);  // it walked
  EXPECT_GT(batched[0]->times().controller_s, 0.0);
  EXPECT_EQ(batched[0]->times().low_level_steps, alone[0]->times().low_level_steps);
}

// a navigator that commands a stand and, at its third step, knocks the robot over
class Knocker : public Navigator {
 public:
  explicit Knocker(PhysicsTier* tier) : tier_(tier) {}
  std::string name() const override { return "knocker"; }
  NavNeeds needs() const override { return {}; }
  void reset(const EpisodeStart&) override { steps_ = 0; }
  Command act(const NavObservation&) override {
    if (++steps_ == 3) tier_->kick({0, 2.0, 0}, {25.0, 0, 0});  // a hard shove and a roll of 25 rad/s
    return {0, 0, 0, 0.30, 0};
  }

 private:
  PhysicsTier* tier_;
  int steps_{0};
};

TEST(PhysicsTier, AKnockOverIsDetectedAndRecordedAsAFall) {
  auto w = flat_world();
  const EvalConfig config = physics_config();
  w->ensure_physics(config.physics);
  PhysicsTier tier(*w->physics);
  Knocker nav(&tier);
  const EpisodeRecord r = run_episode(*w, nav, tier, w->tasks.tasks[0], 0, config);
  EXPECT_TRUE(r.fell);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.outcome(), Outcome::kFall);
  EXPECT_LT(r.time_s, 2.0);  // it ends the episode at once
  testing::TempDir dir("fall");
  write_evaluation({r}, dir.path(), "test");
  const auto back = read_episodes(dir.path());
  ASSERT_EQ(back.size(), 1u);
  EXPECT_TRUE(back[0].fell);
  EXPECT_EQ(back[0].tier, "physics");
  // why: it rolled over (the roll is checked before a trunk contact, which follows it)
  EXPECT_EQ(r.fall_cause, "roll");
  EXPECT_EQ(back[0].fall_cause, r.fall_cause);
  std::ifstream in(dir.path() / "episodes.csv");
  std::string header, row;
  std::getline(in, header), std::getline(in, row);
  EXPECT_NE(header.find(",tier,outcome"), std::string::npos) << header;
  EXPECT_NE(row.find(",physics,fall"), std::string::npos) << row;
}

// walks straight ahead whatever it sees
class Walker : public Navigator {
 public:
  std::string name() const override { return "walker"; }
  NavNeeds needs() const override { return {}; }
  void reset(const EpisodeStart&) override {}
  Command act(const NavObservation&) override { return {0.5, 0, 0, 0.30, 0}; }
};

// issue #45: walking into a wall, each collision's shove (the wall's impulse over the robot's
// mass) is recorded, written and read back
TEST(PhysicsTier, AWallsShoveIsMeasuredPerCollision) {
  World world = make_flat_world({10, 6});
  world.family = "flat";
  world.boxes.push_back(testing::make_box(BoxKind::kWall, 3.2, 3.0, -0.05, 0.8, 0.2, 4.0));
  TaskSet ts;
  ts.world_family = "flat";
  NavTask t;
  t.band = {2, 10};
  t.start = {2.0, 3.0, 0.0};
  t.goal = {5.0, 3.0, 0.0};
  t.shortest_path_m = 5.0;
  ts.tasks.push_back(t);
  auto w = NavWorld::from(std::move(world), std::move(ts), PlannerConfig{});
  EvalConfig config = physics_config();
  config.time_base = 5.0, config.time_per_m = 0.0;
  w->ensure_physics(config.physics);
  Walker nav;
  const EpisodeRecord r = run_episode(*w, nav, w->tasks.tasks[0], 0, config);
  std::printf("[ result ] walking into a wall at 0.5 m/s: %d collisions; t, speed, shove:", r.collisions);
  for (const CollisionRecord& c : r.collision_log) std::printf(" (%.1f s, %.2f, %.3f m/s)", c.t, c.speed, c.shove);
  std::printf("\n");
  ASSERT_GE(r.collisions, 1);
  ASSERT_EQ(static_cast<int>(r.collision_log.size()), r.collisions);
  float hardest = 0;
  for (const CollisionRecord& c : r.collision_log) {
    hardest = std::max(hardest, c.shove);
    EXPECT_GT(c.height, 0.15f);  // the approach: walking upright
    EXPECT_LT(c.t, 5.0f);
  }
  EXPECT_GT(hardest, 0.05);
  EXPECT_GT(r.collision_log[0].speed, 0.2);  // it walked into the wall
  testing::TempDir dir("shoves");
  write_evaluation({r}, dir.path(), "test");
  const auto back = read_episodes(dir.path());
  ASSERT_EQ(back.size(), 1u);
  ASSERT_EQ(back[0].collision_log.size(), r.collision_log.size());
  EXPECT_NEAR(back[0].collision_log[0].shove, r.collision_log[0].shove, 1e-3);
  EXPECT_NEAR(back[0].collision_log[0].speed, r.collision_log[0].speed, 1e-3);
  EXPECT_NEAR(back[0].collision_log[0].t, r.collision_log[0].t, 0.051);
  const nlohmann::json j = diagnostics_json(back)["walker (physics)"]["all"]["collision_shoves"];
  EXPECT_EQ(j["events"].get<int>(), r.collisions);
  EXPECT_GT(j["max_mps"].get<double>(), 0.05);
}

TEST(PhysicsTier, EpisodesAreTheSameAtOneAndTwoThreads) {
  auto w = flat_world(2);
  const EvalConfig config = physics_config();
  w->ensure_physics(config.physics);
  auto run_all = [&](int threads) {
    ThreadLimit limit(threads);
    std::vector<EpisodeRecord> out(w->tasks.tasks.size());
    parallel_for(static_cast<int64_t>(out.size()), [&](int64_t i) {
      auto nav = oracle(*w);
      out[i] = run_episode(*w, *nav, w->tasks.tasks[i], 4, config);
    });
    return out;
  };
  const auto one = run_all(1), two = run_all(2);
  for (size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].success, two[i].success);
    EXPECT_EQ(one[i].time_s, two[i].time_s);
    EXPECT_EQ(one[i].path_length_m, two[i].path_length_m) << "task " << i;
    ASSERT_EQ(one[i].trajectory.size(), two[i].trajectory.size());
    for (size_t k = 0; k < one[i].trajectory.size(); ++k) EXPECT_EQ(one[i].trajectory[k].x, two[i].trajectory[k].x);
  }
}

TEST(PhysicsTier, RefusesUnknownTiersPresetsAndWrongLowLevels) {
  auto w = flat_world();
  EvalConfig config = physics_config();
  config.tier = "warp";
  EXPECT_THROW(make_tier(*w, config), UsageError);
  config.tier = "physics";
  EXPECT_THROW(make_tier(*w, config), Error);  // no physics world built yet
  PhysicsTierConfig bad = config.physics;
  bad.dr = "storm";
  EXPECT_THROW(PhysicsWorld(w->world, bad), Error);
  bad = config.physics;
  bad.policy = bad.policy.parent_path() / "teacher.safetensors";
  EXPECT_THROW(PhysicsWorld(w->world, bad), UsageError);
}

}  // namespace
// the high-level student's roll-outs on the physics tier (issue #21): a share of the navigation task's
// robots in mujoco with the low-level student in the loop, the rest on the body tier. the physics
// robots' proprioception is the simulated trunk's (no added noise), their x_m_hat the estimator's
TEST(PhysicsTier, TheNavigationTaskRunsAShareOfItsRobotsInMujoco) {
  NavigationConfig c;
  c.worlds = {testing::walled_world()};
  c.bands = {{2, 4}};
  c.problems_per_band = 10;
  c.curriculum.enabled = false;
  c.student.enabled = true;
  c.proprio_noise = {0.04, 0.04, 0.4, 0.4, 0.2, 0.1, 0.1, 0.1};
  c.physics.share = 0.5;
  const int N = 4, T = 15;
  auto run = [&](int threads, std::vector<float>& obs, std::vector<float>& crit, std::vector<TierState>& start) {
    ThreadLimit limit(threads);
    NavigationEnv env(c, N, 5);  // one PhysicsWorld a training world, built by the env itself
    for (int i = 0; i < N; ++i) EXPECT_EQ(env.on_physics(i), i % 2 == 1) << i;  // spread over the indices
    for (int i = 0; i < N; ++i) start.push_back(env.tier_state(i));
    StepResult res;
    std::vector<float> act(N * kNumCommands, 0.0f);
    for (int i = 0; i < N; ++i) act[i * kNumCommands] = 0.5f;  // forward, at 3/4 of the vx range
    for (int t = 0; t < T; ++t) env.step(act.data(), res);
    EXPECT_TRUE(res.extras.count("nav/success_rate_physics"));
    EXPECT_TRUE(res.extras.count("nav/fall_rate_physics"));
    obs.assign(static_cast<size_t>(N) * env.obs_layout().size(), 0.0f);
    crit.assign(static_cast<size_t>(N) * env.critic_layout().size(), 0.0f);
    env.observe(obs.data(), crit.data());
    std::vector<TierState> now;
    for (int i = 0; i < N; ++i) now.push_back(env.tier_state(i));
    return now;
  };
  std::vector<float> obs, crit, obs2, crit2;
  std::vector<TierState> start, start2;
  const std::vector<TierState> now = run(1, obs, crit, start), now2 = run(2, obs2, crit2, start2);
  EXPECT_EQ(obs, obs2);  // the same seed, the same numbers, at one thread and at two
  EXPECT_EQ(crit, crit2);
  const ObsLayout sl = navigation_student_layout(c.student.depth_height, c.student.depth_width);
  const ObsLayout& tl = navigation_teacher_layout();
  for (int i = 1; i < N; i += 2) {
    // standing after the settle, then walking: the low-level student moved the robot in mujoco
    EXPECT_GT(start[i].height, 0.2) << i;
    EXPECT_GT(std::hypot(now[i].x - start[i].x, now[i].y - start[i].y), 0.3) << i;
    const float* o = obs.data() + i * sl.size();
    const float* s = crit.data() + i * tl.size();
    // the teacher's slots: the simulated trunk's own values, no noise added
    EXPECT_EQ(s[tl.at("roll_pitch").offset], static_cast<float>(now[i].roll));
    EXPECT_EQ(s[tl.at("linear_velocity_body").offset], static_cast<float>(now[i].vx));
    // x_m_hat: the estimator's, near the true forward speed but not it
    const float dv = o[sl.at("linear_velocity_body").offset] - s[tl.at("linear_velocity_body").offset];
    EXPECT_LT(std::abs(dv), 0.3f);
    EXPECT_NE(dv, 0.0f);
  }
  // the body-tier robots keep their noise on the teacher's slots
  for (int i = 0; i < N; i += 2) {
    EXPECT_NE(crit[i * tl.size() + tl.at("roll_pitch").offset], static_cast<float>(now[i].roll)) << i;
  }
}

}  // namespace hipan
