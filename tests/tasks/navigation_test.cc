// the high-level teacher's task: the reward table by hand, the path-guided
// curriculum's rules, the state count, the observation's slices, refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "../test_dirs.h"
#include "../test_worlds.h"
#include "hipan/core/error.h"
#include "hipan/core/parallel.h"
#include "hipan/robot/obs_layout.h"
#include "hipan/tasks/navigation.h"
#include "hipan/tasks/navigation_rewards.h"
#include "hipan/tasks/path_curriculum.h"
#include "hipan/tasks/registry.h"

namespace hipan {
namespace {

TEST(NavigationRewards, TermsMatchHandValues) {
  // r1: an indicator of the curriculum's reach (PathCurriculum.SubGoalsAreReachedInOrderWithinTheRadius)
  // r2: 1 / sqrt(eta)
  EXPECT_DOUBLE_EQ(reward_state_count(1), 1.0);
  EXPECT_DOUBLE_EQ(reward_state_count(4), 0.5);
  // r3: |1.0 - ||(0.6, 0.8)||| = 0 -> 1; speed 0.5: exp(-0.5 / 0.3) = 0.18888
  EXPECT_NEAR(reward_desired_speed(1.0, 0.6, 0.8), 1.0, 1e-12);
  EXPECT_NEAR(reward_desired_speed(1.0, 0.3, 0.4), 0.188876, 1e-6);
  // r3's cap near a sub-goal (ours, issue #44): min(v_des, rate d); rate 0 keeps v_des
  EXPECT_DOUBLE_EQ(approach_speed(1.0, 0.4, 1.0), 0.4);
  EXPECT_DOUBLE_EQ(approach_speed(0.5, 3.0, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(approach_speed(0.8, 0.1, 0.0), 0.8);
  // r4: (1 - 0.5)^2 + (0 - 0.2)^2 = 0.29
  const Command c{1, 0, 0, 0.3, 0}, c1{0.5, 0, 0, 0.3, 0.2}, c2{0.5, 0, 0, 0.3, 0.6};
  EXPECT_NEAR(reward_command_rate(c, c1), 0.29, 1e-12);
  // r5: c - 2 c1 + c2 = (0.5, 0, 0, 0, 0.2) -> 0.25 + 0.04
  EXPECT_NEAR(reward_smooth_command(c, c1, c2), 0.29, 1e-12);
  // r6: ||(0.5, 0, 0, 0.3, 0) - (0.2, 0.4, 0, 0.3, 0)|| = 0.5
  EXPECT_NEAR(reward_tracking_error({0.5, 0, 0, 0.3, 0}, {0.2, 0.4, 0, 0.3, 0}), 0.5, 1e-12);
  // r7: 0.5^2 + 1 + 4
  EXPECT_NEAR(reward_body_velocity(0.5, 1.0, 2.0), 5.25, 1e-12);
  EXPECT_DOUBLE_EQ(reward_nominal_posture(0.7), 0.7);
  EXPECT_DOUBLE_EQ(reward_flag(true), 1.0);
  EXPECT_DOUBLE_EQ(reward_flag(false), 0.0);
  // r11 (ours): 0.12 m closer
  EXPECT_NEAR(reward_progress(1.0, 0.88), 0.12, 1e-12);
  EXPECT_NEAR(reward_progress(1.0, 1.05), -0.05, 1e-12);
  // with the return's gamma it is gamma Phi(s') - Phi(s), Phi = -d: standing still 10 m away
  // pays (1 - gamma) 10, and a loop's shaping sums to (gamma^T - 1) d, never a profit
  EXPECT_NEAR(reward_progress(10.0, 10.0, 0.99), 0.1, 1e-12);
  EXPECT_NEAR(reward_progress(1.0, 0.88, 0.99), 1.0 - 0.99 * 0.88, 1e-12);
  {
    const double gamma = 0.99;
    const std::vector<double> loop{5.0, 4.0, 4.5, 6.0, 5.0};  // out and back to the same distance
    double discounted = 0, g = 1;
    for (size_t t = 0; t + 1 < loop.size(); ++t) discounted += g * reward_progress(loop[t], loop[t + 1], gamma), g *= gamma;
    EXPECT_NEAR(discounted, 5.0 * (1 - std::pow(gamma, 4)), 1e-12);  // = -Phi(s_0) + gamma^T Phi(s_T)
  }
  // r12 (ours): the backward speed only
  EXPECT_DOUBLE_EQ(reward_backward(-0.4), 0.4);
  EXPECT_DOUBLE_EQ(reward_backward(0.7), 0.0);
  EXPECT_DOUBLE_EQ(reward_backward(0.0), 0.0);
}

TEST(NavigationRewards, WeightedSumUsesTheTablesWeights) {
  NavStep s;
  s.subgoal_reached = true;  // r1 = 1
  s.subgoal_distance_before = s.subgoal_distance = 0.0;  // r11 = 0
  s.visits = 4;              // r2 = 0.5
  s.v_des = 1.0;
  s.achieved = {0.6, 0.8, 0, 0.3, 0};  // r3 = 1
  s.cmd = {0.6, 0.8, 0, 0.3, 0};       // r6 = 0
  s.cmd_prev = s.cmd, s.cmd_prev2 = s.cmd;  // r4 = r5 = 0
  s.vz = 1.0;                               // r7 = 1
  s.joint_deviation_sq = 2.0;               // r8 = 2
  s.beyond_limit = true, s.collision = true;
  NavRewardConfig config = NavRewardConfig::paper();
  config.scale_by_dt = false;
  const NavReward r = navigation_reward(s, config);
  EXPECT_NEAR(r.terms[0], 5.0, 1e-12);
  EXPECT_NEAR(r.terms[1], 0.25, 1e-12);
  EXPECT_NEAR(r.terms[2], 0.25, 1e-12);
  EXPECT_NEAR(r.terms[6], -0.1, 1e-12);
  EXPECT_NEAR(r.terms[7], -0.08, 1e-12);
  EXPECT_NEAR(r.terms[8], -2.5, 1e-12);
  EXPECT_NEAR(r.terms[9], -2.5, 1e-12);
  EXPECT_NEAR(r.total, 5.0 + 0.25 + 0.25 - 0.1 - 0.08 - 5.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.terms[10], 0.0);  // r11 is off in the table's weights
  EXPECT_DOUBLE_EQ(r.terms[11], 0.0);  // r12 too
  s.achieved[0] = -0.5;                // walking backwards at 0.5 m/s: r12 = 0.5
  config.weights[11] = -4.0;
  EXPECT_NEAR(navigation_reward(s, config).terms[11], -2.0, 1e-12);
  config.weights[11] = 0.0;
  s.achieved[0] = 0.6;
  EXPECT_DOUBLE_EQ(r.terms[12], 0.0);  // r13 (a fall) is off in the table's weights
  s.fell = true;
  config.weights[12] = -50.0;
  EXPECT_NEAR(navigation_reward(s, config).terms[12], -50.0, 1e-12);
  config.weights[12] = 0.0;
  s.fell = false;
  config.scale_by_dt = true;  // legged_gym's convention: every term times the 0.1 s step
  EXPECT_NEAR(navigation_reward(s, config).total, 0.1 * r.total, 1e-12);
  config.arrival_scaled_by_dt = false;  // v3 (issue #44): r1 pays the table's 5.0 an arrival
  const NavReward v3 = navigation_reward(s, config);
  EXPECT_NEAR(v3.terms[0], 5.0, 1e-12);
  s.approach_distance = 0.3;  // 0.3 m from the sub-goal at a speed of 1: r3 pays exp(-0.7 / 0.3) with the cap
  config.speed_approach = 1.0;
  EXPECT_NEAR(navigation_reward(s, config).terms[2], 0.25 * 0.1 * std::exp(-0.7 / 0.3), 1e-12);
  config.speed_approach = 0.0;
  EXPECT_NEAR(v3.total, 5.0 + 0.1 * (r.total - 5.0), 1e-12);
}

TEST(NavigationRewards, TheV3FieldsAreReadAndRefusedWhenMalformed) {
  const NavRewardConfig old = NavRewardConfig::from_config(ConfigReader::parse("{}", "test"));
  EXPECT_TRUE(old.arrival_scaled_by_dt);
  EXPECT_FALSE(old.progress_geodesic);
  EXPECT_DOUBLE_EQ(old.progress_gamma, 1.0);  // v1-v2f's r11: d - d'
  const NavRewardConfig v3 = NavRewardConfig::from_config(ConfigReader::parse(
      "{arrival_scaled_by_dt: false, progress_potential: geodesic, progress_gamma: 0.995}", "test"));
  EXPECT_FALSE(v3.arrival_scaled_by_dt);
  EXPECT_TRUE(v3.progress_geodesic);
  EXPECT_DOUBLE_EQ(v3.progress_gamma, 0.995);
  EXPECT_THROW(NavRewardConfig::from_config(ConfigReader::parse("{progress_potential: manhattan}", "test")), Error);
  EXPECT_THROW(NavRewardConfig::from_config(ConfigReader::parse("{progress_gamma: 1.5}", "test")), Error);
}

std::vector<Vec2> straight(double length) { return {Vec2{0, 0}, Vec2{length, 0}}; }

TEST(PathCurriculum, SubGoalsEveryLevelMetresEndingAtTheGoal) {
  PathCurriculumConfig c;
  PathCurriculumState s;
  begin_episode(c, straight(5.5), s);
  ASSERT_EQ(s.subgoals.size(), 6u);  // 1, 2, 3, 4, 5 and the goal
  EXPECT_NEAR(s.subgoals[0].x(), 1.0, 1e-12);
  EXPECT_NEAR(s.subgoals[4].x(), 5.0, 1e-12);
  EXPECT_NEAR(s.subgoals[5].x(), 5.5, 1e-12);
  s.level = 2;
  begin_episode(c, straight(5.5), s);
  ASSERT_EQ(s.subgoals.size(), 3u);  // 2, 4 and the goal
  EXPECT_NEAR(s.subgoals[1].x(), 4.0, 1e-12);
  EXPECT_FALSE(at_final_level(c, 5, 5.5));
  EXPECT_TRUE(at_final_level(c, 6, 5.5));
  s.level = 6;
  begin_episode(c, straight(5.5), s);
  ASSERT_EQ(s.subgoals.size(), 1u);  // the final level: only the goal remains
}

TEST(PathCurriculum, SubGoalsAreReachedInOrderWithinTheRadius) {
  PathCurriculumConfig c;
  PathCurriculumState s;
  begin_episode(c, straight(3.0), s);
  EXPECT_NEAR(observed_subgoal(s).x(), 1.0, 1e-12);
  EXPECT_FALSE(reach_subgoal(c, {2.0, 0.0}, s));   // the second one first: not counted
  EXPECT_FALSE(reach_subgoal(c, {1.0, 0.11}, s));  // outside 0.1 m
  EXPECT_FALSE(reach_subgoal(c, {1.0, 0.1}, s));   // on the radius: not inside
  EXPECT_TRUE(reach_subgoal(c, {1.05, 0.05}, s));
  EXPECT_NEAR(observed_subgoal(s).x(), 2.0, 1e-12);
  EXPECT_TRUE(reach_subgoal(c, {2.0, 0.0}, s));
  EXPECT_FALSE(reached_goal(s));
  EXPECT_TRUE(reach_subgoal(c, {2.99, 0.0}, s));
  EXPECT_TRUE(reached_goal(s));
  EXPECT_FALSE(reach_subgoal(c, {3.0, 0.0}, s));  // nothing left
}

TEST(PathCurriculum, LevelsRiseUntilTheFinalLevelThenANewProblemAfterConsistentSuccess) {
  PathCurriculumConfig c;  // consistent_successes 2
  PathCurriculumState s;
  const double length = 2.5;
  auto o = end_episode(c, true, length, s);
  EXPECT_TRUE(o.level_up);
  EXPECT_EQ(s.level, 2);
  o = end_episode(c, true, length, s);
  EXPECT_EQ(s.level, 3);  // d = 3 >= 2.5: final
  EXPECT_FALSE(o.new_problem);
  o = end_episode(c, true, length, s);
  EXPECT_FALSE(o.level_up);
  EXPECT_FALSE(o.new_problem);  // one success at the final level
  o = end_episode(c, true, length, s);
  EXPECT_TRUE(o.new_problem);  // two in a row
  EXPECT_EQ(s.level, 3);       // until the next problem begins
  EXPECT_EQ(s.final_successes, 0);
  // the paper's rule (SPEC §5): the level belongs to the problem, so a new one starts at k = 1
  begin_problem(c, s);
  EXPECT_EQ(s.level, 1);
  // the earlier reading (v1-v2f): the level carries over to the robot's next problem
  PathCurriculumConfig robot = c;
  robot.level_per_problem = false;
  s.level = 3, s.failures = 2;
  begin_problem(robot, s);
  EXPECT_EQ(s.level, 3);
  EXPECT_EQ(s.failures, 0);
  const ConfigReader bad = ConfigReader::parse("level_scope: world\n", "c.yaml");
  EXPECT_THROW(PathCurriculumConfig::from_config(bad), Error);
  EXPECT_FALSE(PathCurriculumConfig::from_config(ConfigReader::parse("level_scope: robot\n", "c.yaml")).level_per_problem);
}

TEST(PathCurriculum, TimeOutsDemoteAndRepeatedTimeOutsDrawANewProblem) {
  PathCurriculumConfig c;  // demotion 1, max_failures 3
  PathCurriculumState s;
  s.level = 3;
  auto o = end_episode(c, false, 10.0, s);
  EXPECT_EQ(s.level, 2);
  EXPECT_FALSE(o.new_problem);
  end_episode(c, false, 10.0, s);
  EXPECT_EQ(s.level, 1);
  o = end_episode(c, false, 10.0, s);
  EXPECT_EQ(s.level, 1);  // never below 1
  EXPECT_TRUE(o.new_problem);
  EXPECT_EQ(s.failures, 0);
}

TEST(PathCurriculum, DisabledMeansTheGoalAloneAndANewProblemEachEpisode) {
  PathCurriculumConfig c;
  c.enabled = false;
  PathCurriculumState s;
  begin_episode(c, straight(7.0), s);
  ASSERT_EQ(s.subgoals.size(), 1u);
  EXPECT_NEAR(s.subgoals[0].x(), 7.0, 1e-12);
  EXPECT_TRUE(end_episode(c, false, 7.0, s).new_problem);
  EXPECT_TRUE(end_episode(c, true, 7.0, s).new_problem);
}

// the task on a small open world
NavigationConfig open_world_config() {
  NavigationConfig c;
  c.worlds = {testing::open_world()};
  c.bands = {{2, 5}};
  c.problems_per_band = 20;
  c.response_randomisation = 0.25;
  return c;
}

// issue #46: the physics fine-tune's config is v3's with memory, half the robots in mujoco under the
// train preset and its pushes, batched through the student, and no second widening on resume
TEST(NavigationEnv, ThePhysicsFineTuneConfigIsV3sWithHalfItsRobotsInMujoco) {
  const ConfigReader reader = ConfigReader::load(config_dir() / "train" / "navigation-teacher-physics.yaml");
  const NavigationConfig c = NavigationConfig::from_config(reader.child("env"));
  EXPECT_EQ(c.physics.share, 0.5);
  EXPECT_EQ(c.physics.tier.dr, "train");
  EXPECT_TRUE(c.physics.tier.pushes);
  EXPECT_EQ(c.physics.controller_batch, 64);
  EXPECT_TRUE(c.visit_channel);
  const ConfigReader v3 = ConfigReader::load(config_dir() / "train" / "navigation-teacher-v3-visits.yaml");
  EXPECT_EQ(NavigationConfig::from_config(v3.child("env")).physics.share, 0.0);
  // the cap leaves issue #46's 4 h beyond the clock of the checkpoint it resumes (its metrics' last row)
  std::ifstream metrics(config_dir().parent_path() / "models" / "highlevel" / "teacher-metrics.csv");
  std::string line, last;
  while (std::getline(metrics, line)) {
    if (!line.empty()) last = line;
  }
  std::stringstream row(last);
  std::string field;
  for (int k = 0; k < 3; ++k) std::getline(row, field, ',');  // iteration, samples, wall_s
  const double clock_h = std::stod(field) / 3600;
  EXPECT_GT(clock_h, 9.0);
  EXPECT_NEAR(reader.get_double("max_wall_hours", 0) - clock_h, 4.0, 0.05);
}

TEST(NavigationEnv, ObservationSlicesHoldTheMapsTheStateAndTheSubGoal) {
  const ObsLayout& l = navigation_teacher_layout();
  EXPECT_EQ(l.size(), 1694 + 651 + 2 + 3 + 5 + 3 + 1 + 1 + 3);
  EXPECT_EQ(l.at("map25d").offset, l.at("map3d").offset + 1694);  // contiguous, for the encoder
  NavigationEnv env(open_world_config(), 2, 3);
  std::vector<float> obs(2 * l.size()), crit(2 * l.size());
  env.observe(obs.data(), crit.data());
  EXPECT_EQ(obs, crit);
  const BodyState& s = env.body_state(1);
  const float* o = obs.data() + l.size();
  // the maps are the crop at the robot's pose
  std::vector<float> m3(1694), m25(651);
  crop_local_maps(env.worlds()[0].planner->maps(), LocalMapsConfig{}, {s.x, s.y, s.yaw}, m3.data(), m25.data());
  EXPECT_TRUE(std::equal(m3.begin(), m3.end(), o + l.at("map3d").offset));
  EXPECT_TRUE(std::equal(m25.begin(), m25.end(), o + l.at("map25d").offset));
  // the sub-goal in the body frame
  const Vec2 g = observed_subgoal(env.curriculum(1));
  const double dx = g.x() - s.x, dy = g.y() - s.y;
  const int sg = l.at("subgoal_body").offset;
  EXPECT_NEAR(o[sg], std::cos(s.yaw) * dx + std::sin(s.yaw) * dy, 1e-5);
  EXPECT_NEAR(o[sg + 1], -std::sin(s.yaw) * dx + std::cos(s.yaw) * dy, 1e-5);
  // level 1: the first sub-goal lies 1 m along the path, so at most 1 m away
  EXPECT_LE(std::hypot(o[sg], o[sg + 1]), 1.0 + 1e-4);
  EXPECT_GT(std::hypot(o[sg], o[sg + 1]), 0.3);
  // the nominal posture and the previous command at rest
  EXPECT_NEAR(o[l.at("height").offset], 0.30, 1e-6);
  EXPECT_NEAR(o[l.at("previous_command").offset + 3], 0.30, 1e-6);
}

TEST(NavigationEnv, ProprioNoiseTouchesOnlyItsSlotsWithItsSizeAndRepeatsWithinAStep) {
  const ObsLayout& l = navigation_teacher_layout();
  const int n = 64;
  NavigationConfig quiet = open_world_config();
  NavigationConfig noisy = quiet;
  noisy.proprio_noise = {0.04, 0.04, 0.4, 0.4, 0.2, 0.1, 0.1, 0.1};
  NavigationEnv a(quiet, n, 3), b(noisy, n, 3);
  std::vector<float> oa(n * l.size()), ob(n * l.size()), ob2(n * l.size()), crit(n * l.size());
  a.observe(oa.data(), crit.data());
  b.observe(ob.data(), crit.data());
  b.observe(ob2.data(), crit.data());
  EXPECT_EQ(ob, ob2);  // observe is a pure read: the step's noise, drawn again
  const int rp = l.at("roll_pitch").offset, w = l.at("angular_velocity_body").offset,
            v = l.at("linear_velocity_body").offset;
  const std::vector<std::pair<int, double>> slots{{rp, 0.04}, {rp + 1, 0.04}, {w, 0.4},    {w + 1, 0.4},
                                                  {w + 2, 0.2}, {v, 0.1},       {v + 1, 0.1}, {v + 2, 0.1}};
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < l.size(); ++k) {
      const bool slot = std::any_of(slots.begin(), slots.end(), [&](const auto& s) { return s.first == k; });
      if (!slot) ASSERT_EQ(oa[i * l.size() + k], ob[i * l.size() + k]) << "robot " << i << ", slot " << k;
    }
  }
  // the spread over the robots at rest is the configured standard deviation (within sampling error)
  for (const auto& [k, sd] : slots) {
    double ss = 0;
    for (int i = 0; i < n; ++i) ss += std::pow(ob[i * l.size() + k] - oa[i * l.size() + k], 2);
    EXPECT_NEAR(std::sqrt(ss / n), sd, 0.35 * sd) << "slot " << k;
  }
  // a step later the noise is another draw
  StepResult res;
  std::vector<float> act(n * 5, 0.0f);
  b.step(act.data(), res);
  b.observe(ob2.data(), crit.data());
  EXPECT_NE(ob2[w], ob[w]);
}

TEST(NavigationEnv, ProprioNoiseIsReadFromItsSectionAndRefusedWhenMalformed) {
  const auto read = [](const std::string& yaml) {
    return NavigationConfig::from_config(ConfigReader::parse(yaml, "test.yaml"));
  };
  const NavigationConfig c =
      read("proprio_noise: {roll_pitch: 0.05, angular_velocity: [0.3, 0.2, 0.1], linear_velocity: [0.1, 0.0, 0.2]}\n");
  EXPECT_EQ(c.proprio_noise, (std::array<double, 8>{0.05, 0.05, 0.3, 0.2, 0.1, 0.1, 0.0, 0.2}));
  EXPECT_EQ(read("family: train\n").proprio_noise, (std::array<double, 8>{}));
  try {
    read("proprio_noise: {angular_velocity: [0.3, 0.2]}\n");
    FAIL() << "a two-element angular_velocity was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("angular_velocity"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("test.yaml"), std::string::npos) << e.what();
  }
}

TEST(NavigationEnv, TheStateCountRisesWhileStandingAndClearsPerEpisode) {
  NavigationEnv env(open_world_config(), 1, 4);
  StepResult res;
  // a stand: vx = vy = wz = 0 (the action's centre), nominal-ish posture
  const float stand[5] = {0, 0, 0, 0.33f, 0};
  for (int k = 1; k <= 6; ++k) {
    env.step(stand, res);
    EXPECT_EQ(env.visits(0), k) << "step " << k;
  }
  env.reset({0});
  EXPECT_EQ(env.visits(0), 0);
  // walking forward leaves the cell: the new cell starts from 1
  const float walk[5] = {0.6f, 0, 0, 0.33f, 0};  // vx 0.9 m/s
  int fresh = 0;
  for (int k = 0; k < 30; ++k) {
    env.step(walk, res);
    fresh += env.visits(0) == 1;
  }
  EXPECT_GE(fresh, 2) << "a walk enters new cells";
}

// issue #44: with visit_channel the teacher observes its state count beside M_2.5D, the count of
// the cell it stands in at the map's centre
TEST(NavigationEnv, TheVisitsChannelShowsTheStateCount) {
  NavigationConfig c = open_world_config();
  c.visit_channel = true;
  NavigationEnv env(c, 2, 4);
  const ObsLayout& l = env.obs_layout();
  ASSERT_EQ(&l, &navigation_teacher_visits_layout());
  EXPECT_EQ(&env.critic_layout(), &l);
  const ObsSlice& v = l.at("visits25d");
  EXPECT_EQ(v.offset, l.at("map25d").offset + 651);  // right after M_2.5D: its second channel
  EXPECT_EQ(l.size(), navigation_teacher_layout().size() + 651);
  StepResult res;
  std::vector<float> obs(2 * l.size()), crit(2 * l.size());
  env.observe(obs.data(), crit.data());
  EXPECT_TRUE(std::all_of(obs.begin() + v.offset, obs.begin() + v.offset + v.size, [](float x) { return x == 0; }));
  const float stand[10] = {0, 0, 0, 0.33f, 0, 0, 0, 0, 0.33f, 0};
  for (int k = 1; k <= 5; ++k) env.step(stand, res);
  env.observe(obs.data(), crit.data());
  const LocalMapsConfig mc;
  const int centre = 10 * mc.map25d_y.n + 10;  // (lx, ly) = (0, 0)
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(env.visits(i), 5);
    EXPECT_EQ(obs[i * l.size() + v.offset + centre], visit_channel_value(5)) << "robot " << i;
  }
  // the other slices are the plain layout's
  NavigationEnv plain(open_world_config(), 2, 4);
  for (int k = 1; k <= 5; ++k) plain.step(stand, res);
  const ObsLayout& pl = plain.obs_layout();
  std::vector<float> pobs(2 * pl.size()), pcrit(2 * pl.size());
  plain.observe(pobs.data(), pcrit.data());
  for (const ObsSlice& sl : pl.slices) {
    for (int k = 0; k < sl.size; ++k) ASSERT_EQ(obs[l.at(sl.name).offset + k], pobs[sl.offset + k]) << sl.name;
  }
}

TEST(NavigationEnv, CommandsAreTheRangesAndBeyondIsFlagged) {
  bool beyond = false;
  const float a[5] = {1, -1, 0, -1, 0.5f};
  const Command c = command_from_action(a, &beyond);
  EXPECT_FALSE(beyond);
  EXPECT_DOUBLE_EQ(c[0], 1.5);
  EXPECT_DOUBLE_EQ(c[1], -1.0);
  EXPECT_DOUBLE_EQ(c[2], 0.0);
  EXPECT_NEAR(c[3], 0.1, 1e-12);
  EXPECT_NEAR(c[4], 0.5, 1e-12);
  const float b[5] = {2, 0, 0, 0, 0};
  EXPECT_DOUBLE_EQ(command_from_action(b, &beyond)[0], 1.5);  // clipped
  EXPECT_TRUE(beyond);
}

TEST(NavigationEnv, ResponseRandomisationStaysWithinItsBounds) {
  const ResponseModel base = ResponseModel::provisional();
  Rng rng(1, 2);
  for (int n = 0; n < 200; ++n) {
    const ResponseModel m = randomize_response(base, 0.25, 0.30, rng);
    for (int k = 0; k < kNumCommands; ++k) {
      for (size_t p = 0; p < m.channels[k].points.size(); ++p) {
        const double g = m.channels[k].points[p].gain / base.channels[k].points[p].gain;
        ASSERT_GE(g, 0.75 - 1e-12);
        ASSERT_LE(g, 1.25 + 1e-12);
      }
    }
    ASSERT_GE(m.channels[3].range[0], base.channels[3].range[0]);  // the reach only shrinks
    ASSERT_LE(std::abs(m.channels[4].range[1]), std::abs(base.channels[4].range[1]) + 1e-12);
  }
}

TEST(NavigationEnv, RefusesAFamilyWithoutStandingSpaceAndAMissingResponseFile) {
  NavigationConfig c = open_world_config();
  // a world filled by one low table: nowhere to stand in the nominal posture
  c.worlds[0].boxes = {testing::make_box(BoxKind::kTable, 4.0, 4.0, 0.15, 0.2, 4.0, 4.0)};
  try {
    NavigationEnv env(c, 1, 0);
    FAIL() << "a world without standing space was accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("no standing space"), std::string::npos) << e.what();
  }
  NavigationConfig d = open_world_config();
  d.response_file = "/nonexistent/response.yaml";
  try {
    NavigationEnv env(d, 1, 0);
    FAIL() << "a missing response file was accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/response.yaml"), std::string::npos) << e.what();
  }
}

// a response file with a measured posture table: a uniform fall hazard and joint deviation
std::string posture_response(const testing::TempDir& dir, double falls_per_s, double deviation) {
  ResponseModel m = default_response();
  PostureTable& t = m.posture;
  t.heights = {0.1, 0.4};
  t.rolls = {-1, 1};
  t.joint_deviation.assign(4, deviation);
  t.fall_rate.assign(4, falls_per_s);
  const auto file = dir / "response.yaml";
  m.save(file);
  return file.string();
}

// the body tier's measured hazard ends episodes as failures (terminal, not bootstrapped) and is
// logged; r8 reads the table's deviation
TEST(NavigationEnv, FallsEndEpisodesAndR8ReadsTheMeasuredTable) {
  const testing::TempDir dir("nav_falls");
  NavigationConfig c = open_world_config();
  c.response_randomisation = 0;
  c.response_file = posture_response(dir, 50.0, 2.0);  // p = 1 - exp(-5) a step
  c.rewards.weights[12] = -50.0;                        // r13: a fall
  const int n = 16;
  NavigationEnv env(c, n, 5);
  const std::vector<float> stand(static_cast<size_t>(n) * 5, 0.0f);
  StepResult res;
  env.step(stand.data(), res);
  int ended = 0, truncated = 0;
  for (int i = 0; i < n; ++i) ended += res.terminated[i], truncated += res.truncated[i];
  EXPECT_GE(ended, 14);
  EXPECT_EQ(truncated, 0);
  EXPECT_GT(res.extras.at("nav/fall_rate"), 0.8);
  EXPECT_EQ(res.extras.at("nav/success_rate"), 0.0);
  // r13 = weight x dt on exactly the robots that fell (the log's first step is its mean)
  EXPECT_NEAR(res.extras.at("reward/r13_fall"), -50.0 * 0.1 * ended / n, 1e-9);
  // no hazard: no falls; r8 = weight x deviation x dt on every robot
  c.response_file = posture_response(dir, 0.0, 2.0);
  NavigationEnv calm(c, n, 5);
  calm.step(stand.data(), res);
  for (int i = 0; i < n; ++i) EXPECT_FALSE(res.terminated[i]);
  EXPECT_EQ(res.extras.at("nav/fall_rate"), 0.0);
  EXPECT_EQ(res.extras.at("reward/r13_fall"), 0.0);
  EXPECT_NEAR(res.extras.at("reward/r8_nominal_posture"), -0.04 * 2.0 * 0.1, 1e-12);
  // the estimate when asked for: at the nominal posture it is ~0
  c.posture_cost_measured = false;
  c.posture_cost_height = 180, c.posture_cost_roll = 4;
  NavigationEnv estimate(c, n, 5);
  const std::vector<float> nominal_stand = [&] {
    std::vector<float> a(static_cast<size_t>(n) * 5, 0.0f);
    for (int i = 0; i < n; ++i) a[i * 5 + 3] = 1.0f / 3;  // h = 0.25 + 0.15 / 3 = 0.30
    return a;
  }();
  estimate.step(nominal_stand.data(), res);
  EXPECT_GT(res.extras.at("reward/r8_nominal_posture"), -0.04 * 0.05 * 0.1);
}

TEST(NavigationEnv, StepsDoNotDependOnTheThreadCount) {
  auto run = [](int threads) {
    ThreadLimit limit(threads);
    NavigationEnv env(open_world_config(), 16, 6);
    StepResult res;
    std::vector<float> act(16 * 5);
    std::vector<float> rewards;
    Rng rng(2, 3);
    for (int k = 0; k < 40; ++k) {
      for (float& a : act) a = static_cast<float>(rng.uniform(-1.2, 1.2));
      env.step(act.data(), res);
      rewards.insert(rewards.end(), res.rewards.begin(), res.rewards.end());
    }
    return rewards;
  };
  EXPECT_EQ(run(1), run(2));
}

// r11 on the geodesic cost-to-go (issue #44): walking straight at the goal in the open is paid what
// the euclidean version pays, d - gamma d'; the field reaches round the table, where the straight line
// does not
TEST(NavigationEnv, GeodesicProgressIsTheCostToGosShapingTerm) {
  NavigationConfig c = open_world_config();
  c.rewards.weights[10] = 1.0;
  c.rewards.scale_by_dt = false;
  c.rewards.progress_geodesic = true;
  c.rewards.progress_gamma = 0.99;
  c.curriculum.enabled = false;
  NavigationEnv env(c, 1, 4);
  const NavTrainingWorld& w = env.worlds()[0];
  const CostToGo field = w.planner->cost_to_go(env.problem(0).goal);
  const Vec2 goal = env.problem(0).goal;
  EXPECT_NEAR(field.at(goal), 0.0, 0.1);
  // a point in the open with a clear line to the goal: the geodesic is the straight line, within the grid's octile error
  const TierState& s0 = env.tier_state(0);
  const double d0 = field.at({s0.x, s0.y});
  ASSERT_TRUE(std::isfinite(d0));
  EXPECT_GE(d0, (Vec2{s0.x, s0.y} - goal).norm() - 0.15);
  StepResult res;
  const float walk[5] = {0.6f, 0, 0, 0.33f, 0};
  env.step(walk, res);
  const TierState& s1 = env.tier_state(0);
  const double d1 = field.at({s1.x, s1.y});
  // the reward's r11 is this step's d0 - gamma d1 (the other terms are off or known)
  NavigationConfig only = c;
  for (int k = 0; k < kNumNavTerms; ++k) only.rewards.weights[k] = k == 10 ? 1.0 : 0.0;
  NavigationEnv env2(only, 1, 4);
  StepResult res2;
  env2.step(walk, res2);
  EXPECT_NEAR(res2.rewards[0], d0 - 0.99 * d1, 1e-5);
  // the table's inside is off the graph: the field there is +inf and the step pays nothing
  EXPECT_TRUE(std::isinf(field.at({4.0, 4.0})) || field.at({4.0, 4.0}) > 0);
}

// new problems are drawn with the detours weighted (issue #44's rule): the share of robots on problems
// over detour_above follows w p / (w p + 1 - p), p the share of such problems
TEST(NavigationEnv, TheDrawWeightsDetours) {
  NavigationConfig c = open_world_config();
  c.problems_per_band = 40;
  c.bands = {{2, 7}};
  c.detour_above = 1.05;
  NavigationEnv probe(c, 1, 1);
  const auto& problems = probe.worlds()[0].problems;
  int detours = 0;
  for (const NavProblem& p : problems) {
    EXPECT_GE(p.detour, 1.0 - 1e-9);
    detours += p.detour > c.detour_above;
  }
  ASSERT_GT(detours, 0) << "the table makes some problems detour";
  ASSERT_LT(detours, static_cast<int>(problems.size()));
  const double p = static_cast<double>(detours) / problems.size();
  const auto drawn_share = [&](double weight) {
    NavigationConfig k = c;
    k.detour_weight = weight;
    NavigationEnv env(k, 2000, 11);  // each robot draws its first problem
    int over = 0;
    for (int i = 0; i < env.num_envs(); ++i) over += env.problem(i).detour > c.detour_above;
    return static_cast<double>(over) / env.num_envs();
  };
  EXPECT_NEAR(drawn_share(1.0), p, 0.04);
  EXPECT_NEAR(drawn_share(6.0), 6 * p / (6 * p + 1 - p), 0.04);
}

// the time-out (issue #44): time_base + time_per_m per metre of l, the shortest feasible path, as in
// the evaluation (time_per_m_of: shortest_path), or of the gvd path (v1-v2f)
TEST(NavigationEnv, TheTimeOutCountsTheChosenPathsMetres) {
  for (bool shortest : {true, false}) {
    NavigationConfig c = open_world_config();
    c.time_base = 1.0, c.time_per_m = 0.5;
    c.time_from_shortest = shortest;
    c.body.falls = false;
    NavigationEnv env(c, 1, 4);
    const NavProblem p = env.problem(0);
    EXPECT_GE(p.length, p.shortest - 1e-9);
    const int expected = static_cast<int>(std::ceil((1.0 + 0.5 * (shortest ? p.shortest : p.length)) / 0.1));
    const float stand[5] = {0, 0, 0, 0.33f, 0};
    StepResult res;
    int steps = 0;
    do {
      env.step(stand, res);
      ++steps;
    } while (!res.truncated[0] && !res.terminated[0] && steps < 10000);
    EXPECT_TRUE(res.truncated[0]);
    EXPECT_EQ(steps, expected) << (shortest ? "shortest" : "gvd");
  }
}

TEST(NavigationEnv, SaveAndLoadKeepTheLevelsAndProblems) {
  NavigationEnv a(open_world_config(), 3, 8);
  a.set_problem(1, 0, 2);
  StepResult res;
  std::vector<float> act(15, 0.3f);
  for (int k = 0; k < 5; ++k) a.step(act.data(), res);
  NavigationEnv b(open_world_config(), 3, 9);
  b.load_state(a.save_state());
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(b.curriculum(i).level, a.curriculum(i).level);
    EXPECT_EQ(b.problem(i).length, a.problem(i).length);
  }
  EXPECT_THROW(NavigationEnv(open_world_config(), 2, 9).load_state(a.save_state()), Error);
}

}  // namespace
}  // namespace hipan

namespace hipan {

// the student's observation (issue #21): the depth image normalised in [0, 1] and resized, the
// teacher's non-map slices with noise on x_m only, the final goal; the teacher's state beside it
TEST(NavigationEnv, TheStudentObservesDepthProprioceptionAndTheFinalGoalDeterministically) {
  NavigationConfig c;
  c.worlds = {testing::walled_world()};
  c.bands = {{2, 4}};
  c.problems_per_band = 10;
  c.curriculum.enabled = false;
  c.student.enabled = true;
  const int N = 3;
  auto run = [&](std::vector<float>& obs, std::vector<float>& crit) {
    NavigationEnv env(c, N, 5);
    obs.assign(static_cast<size_t>(N) * env.obs_layout().size(), 0.0f);
    crit.assign(static_cast<size_t>(N) * env.critic_layout().size(), 0.0f);
    StepResult res;
    const std::vector<float> act(N * kNumCommands, 0.3f);
    for (int t = 0; t < 12; ++t) env.step(act.data(), res);
    env.observe(obs.data(), crit.data());
  };
  std::vector<float> obs, crit, obs2, crit2;
  run(obs, crit);
  run(obs2, crit2);
  EXPECT_EQ(obs, obs2);  // the same seed, the same numbers (the env's threads notwithstanding)
  EXPECT_EQ(crit, crit2);
  const ObsLayout sl = navigation_student_layout(c.student.depth_height, c.student.depth_width);
  const ObsLayout& tl = navigation_teacher_layout();
  const ObsSlice& d = sl.at("depth");
  for (int i = 0; i < N; ++i) {
    const float* o = obs.data() + i * sl.size();
    const float* s = crit.data() + i * tl.size();
    const auto [lo, hi] = std::minmax_element(o + d.offset, o + d.offset + d.size);
    EXPECT_GE(*lo, 0.0f);
    EXPECT_LE(*hi, 1.0f);
    EXPECT_LT(*lo, *hi);  // the walls and the ground make an image, not a constant
    for (const char* name : {"roll_pitch", "angular_velocity_body", "previous_command"}) {
      for (int k = 0; k < sl.at(name).size; ++k) EXPECT_EQ(o[sl.at(name).offset + k], s[tl.at(name).offset + k]) << name;
    }
    // the goal: the same in the plane; its height over the ground here from the estimated h, as on a robot
    const std::array<double, 5> error = default_response().motion_estimate_error;
    for (int k = 0; k < 2; ++k) EXPECT_EQ(o[sl.at("goal_body").offset + k], s[tl.at("subgoal_body").offset + k]);
    EXPECT_LT(std::abs(o[sl.at("goal_body").offset + 2] - s[tl.at("subgoal_body").offset + 2]), 5 * error[3]);
    // x_m_hat: x_m within five standard deviations of the response file's measured error, and not equal to it
    const float dv = o[sl.at("linear_velocity_body").offset] - s[tl.at("linear_velocity_body").offset];
    EXPECT_GT(error[0], 0.0);
    EXPECT_LT(std::abs(dv), 5 * error[0]);
    EXPECT_NE(dv, 0.0f);
  }
  // the teacher sees the final goal: no sub-goals without the curriculum
  NavigationConfig bad = c;
  bad.curriculum.enabled = true;
  EXPECT_THROW(NavigationEnv(bad, 1, 5), UsageError);
}

}  // namespace hipan
