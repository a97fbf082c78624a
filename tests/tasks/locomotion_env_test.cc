#include "hipan/tasks/locomotion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

#include "hipan/core/error.h"
#include "hipan/robot/obs_layout.h"

namespace hipan {
namespace {

LocomotionConfig flat_config() {
  LocomotionConfig c;
  c.flat = true;
  c.dr_preset = "none";
  return c;
}

// a 2-level terrain of 3 m tiles, nothing randomised
LocomotionConfig small_terrain_config() {
  LocomotionConfig c;
  c.terrain.levels = 2;
  c.terrain.tile_size = 3.0;
  c.terrain.platform = 1.0;
  c.terrain.border = 1.0;
  c.dr_preset = "none";
  return c;
}

// the terrain promotion's "along_command" progress: a step along the command counts whole, sway
// across it nothing, a step backwards against it; the command is in the body frame
TEST(LocomotionEnv, ProgressAlongTheCommandLeavesSwayOut) {
  EXPECT_NEAR(progress_along_command({0.01, 0.0}, 0.0, 0.5, 0.0), 0.01, 1e-12);
  EXPECT_NEAR(progress_along_command({0.0, 0.01}, 0.0, 0.5, 0.0), 0.0, 1e-12);  // sway
  EXPECT_NEAR(progress_along_command({-0.01, 0.0}, 0.0, 0.5, 0.0), -0.01, 1e-12);
  // facing +y, a forward command points along +y in the world; a lateral one (vy > 0) along -x
  EXPECT_NEAR(progress_along_command({0.0, 0.02}, kPi / 2, 0.3, 0.0), 0.02, 1e-12);
  EXPECT_NEAR(progress_along_command({-0.02, 0.0}, kPi / 2, 0.0, 0.3), 0.02, 1e-12);
  EXPECT_EQ(progress_along_command({0.02, 0.02}, 0.0, 0.0, 0.0), 0.0);  // standing: nothing to walk
  // a trot in place: sway back and forth across, and a little along, sums to the little along
  double path = 0, along = 0;
  for (int k = 0; k < 1000; ++k) {
    const Vec2 d{0.0002, (k % 2 ? 1 : -1) * 0.004};
    path += d.norm(), along += progress_along_command(d, 0.0, 0.2, 0.0);
  }
  EXPECT_GT(path, 4.0);
  EXPECT_NEAR(along, 0.2, 1e-9);
  // the default is v1-v8f's rule, so that their runs resume unchanged
  EXPECT_EQ(LocomotionConfig{}.terrain_progress, LocomotionConfig::Progress::kPath);
}

TEST(LocomotionEnv, TeacherLayoutIsTheStateOfSpec4) {
  const ObsLayout l = locomotion_teacher_layout();
  EXPECT_EQ(l.size(), 57 + 5 + 5 + 18 + 17 * 11);
  EXPECT_EQ(l.at("command").offset, 57);
  EXPECT_EQ(l.at("motion").offset, 62);
  EXPECT_EQ(l.at("domain").offset, 67);
  EXPECT_EQ(l.at("height_scan").offset, 85);
}

// the mirror's map is what a mirrored robot observes: robot 1 is robot 0 reflected in its own
// sagittal plane (legs swapped, hips, roll, lateral speed and yaw-rate command negated)
TEST(LocomotionEnv, TheMirrorIsWhatTheMirroredRobotObserves) {
  LocomotionEnv env(flat_config(), 2, 7);
  const std::array<double, kNumCommands> cmd{0.5, 0.2, 0.3, 0.25, 0.1};
  env.hold_command(0, cmd);
  env.hold_command(1, std::array<double, kNumCommands>{0.5, -0.2, -0.3, 0.25, -0.1});
  RobotState a;
  a.position = {5, 5, 0.6};  // in the air: no contacts, the same ground under both
  a.roll = 0.2, a.pitch = 0.1;
  a.linear_velocity = {0.3, 0.2, -0.1};
  const RobotSpec& spec = RobotSpec::go1();
  for (int j = 0; j < kNumJoints; ++j) a.q[j] = spec.q0[j] + 0.05 * (j + 1) * (j % 2 ? 1 : -1);
  RobotState b = a;
  b.roll = -a.roll;
  b.linear_velocity.y() = -a.linear_velocity.y();
  const SignedPermutation joints = joint_mirror();
  for (int j = 0; j < kNumJoints; ++j) b.q[j] = joints.sign[j] * a.q[joints.source[j]];
  env.sim().set_state(0, a);
  env.sim().set_state(1, b);
  const int d = env.obs_layout().size();
  std::vector<float> obs(2 * d), mirrored(d);
  env.observe(obs.data(), nullptr);
  const Symmetry sym = env.symmetry();
  ASSERT_EQ(sym.obs.size(), d);
  sym.obs.apply(obs.data(), mirrored.data());
  for (int k = 0; k < d; ++k) {
    EXPECT_NEAR(mirrored[k], obs[d + k], 1e-4) << "entry " << k << " (slice " << [&] {
      for (const auto& sl : env.obs_layout().slices)
        if (k >= sl.offset && k < sl.offset + sl.size) return sl.name;
      return std::string("?");
    }() << ")";
  }
  // and it is an involution, for the student's layout as for the teacher's
  for (const ObsLayout& layout : {locomotion_teacher_layout(), locomotion_student_layout(3)}) {
    const SignedPermutation m = locomotion_mirror(layout);
    std::vector<float> x(layout.size()), y(layout.size()), z(layout.size());
    for (int k = 0; k < layout.size(); ++k) x[k] = 0.1f * static_cast<float>(k % 17) - 0.7f;
    m.apply(x.data(), y.data());
    m.apply(y.data(), z.data());
    EXPECT_EQ(x, z) << layout.name;
    EXPECT_NE(x, y) << layout.name;
  }
  EXPECT_THROW(locomotion_mirror(ObsLayout::sequential("other", {{"mystery", 3}})), Error);
}

TEST(LocomotionEnv, RandomInitialAgesSpreadTheFirstEpisodes) {
  LocomotionConfig c = flat_config();
  c.random_initial_age = true;
  LocomotionEnv env(c, 16, 7);
  std::set<int> ages;
  for (int i = 0; i < 16; ++i) {
    EXPECT_GE(env.episode_age(i), 0);
    EXPECT_LT(env.episode_age(i), 1000);  // 20 s at 50 hz
    ages.insert(env.episode_age(i));
  }
  EXPECT_GT(ages.size(), 12u);
  LocomotionEnv plain(flat_config(), 4, 7);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(plain.episode_age(i), 0);
}

TEST(LocomotionEnv, ObservationsCarryTheHeldCommandAndTheState) {
  LocomotionEnv env(flat_config(), 2, 7);
  const std::array<double, kNumCommands> cmd{0.5, -0.2, 0.3, 0.22, 0.1};
  env.hold_command(1, cmd);
  const int d = env.obs_layout().size();
  std::vector<float> obs(2 * d), critic(2 * d);
  env.observe(obs.data(), critic.data());
  EXPECT_EQ(obs, critic);
  const int c0 = env.obs_layout().at("command").offset;
  for (int k = 0; k < kNumCommands; ++k) EXPECT_FLOAT_EQ(obs[d + c0 + k], static_cast<float>(cmd[k]));
  // x_m's height slot matches the sim's ground ray; the scan reads base height on flat ground
  const int m0 = env.obs_layout().at("motion").offset, s0 = env.obs_layout().at("height_scan").offset;
  EXPECT_NEAR(obs[m0 + 3], env.sim().base_height(0), 1e-5);
  EXPECT_NEAR(obs[s0], env.sim().base_position(0).z(), 1e-4);
}

TEST(LocomotionEnv, StandingStillEarnsTrackingRewardAndNoFalls) {
  LocomotionEnv env(flat_config(), 2, 7);
  for (int i = 0; i < 2; ++i) env.hold_command(i, std::array<double, kNumCommands>{0, 0, 0, 0.28, 0});
  std::vector<float> zeros(2 * kNumJoints, 0.0f);
  StepResult res;
  double total = 0;
  for (int t = 0; t < 100; ++t) {
    env.step(zeros.data(), res);
    for (int i = 0; i < 2; ++i) {
      ASSERT_TRUE(std::isfinite(res.rewards[i]));
      ASSERT_FALSE(res.terminated[i]) << "step " << t;
      total += res.rewards[i];
    }
  }
  EXPECT_GT(total / 200, 0.3 * 0.02);  // velocity and yaw terms alone give 0.6 dt
  EXPECT_EQ(env.falls(), 0);
  EXPECT_NEAR(env.achieved(0)[kCmdHeight], 0.28, 0.03);
}

TEST(LocomotionEnv, AStandingShareOfCommandsStandsWithTheirPosture) {
  LocomotionConfig c = flat_config();
  c.command_curriculum = false;  // uniform over the full ranges
  const int n = 64;
  auto standing = [&](double share) {
    c.standing_share = share;
    LocomotionEnv env(c, n, 3);
    int still = 0;
    double h_lo = 1, h_hi = 0;
    for (int i = 0; i < n; ++i) {
      const auto& cmd = env.command(i);
      const bool zero = cmd[kCmdVx] == 0 && cmd[kCmdVy] == 0 && cmd[kCmdWz] == 0;
      still += zero;
      if (zero) h_lo = std::min(h_lo, cmd[kCmdHeight]), h_hi = std::max(h_hi, cmd[kCmdHeight]);
    }
    return std::make_tuple(still, h_lo, h_hi);
  };
  EXPECT_EQ(std::get<0>(standing(0.0)), 0);
  const auto [all, lo, hi] = standing(1.0);
  EXPECT_EQ(all, n);
  EXPECT_GT(hi - lo, 0.1) << "the posture is still drawn over its range";
  const int some = std::get<0>(standing(0.25));
  EXPECT_GT(some, 5);
  EXPECT_LT(some, 30);
  ConfigReader bad = ConfigReader::parse("commands: {standing_share: 1.5}", "bad.yaml");
  EXPECT_THROW(LocomotionConfig::from_config(bad), Error);
}

TEST(LocomotionEnv, TheActionPenaltiesReadDqNotTheRawOutput) {
  // SPEC §4: a = dq, the pd targets are q0 + dq = q0 + action_scale * output
  LocomotionEnv env(flat_config(), 1, 3);
  env.hold_command(0, std::array<double, kNumCommands>{0, 0, 0, 0.28, 0});
  std::vector<float> ones(kNumJoints, 1.0f), zeros(kNumJoints, 0.0f);
  StepResult res;
  env.step(ones.data(), res);
  env.step(zeros.data(), res);
  const LocoRewardConfig& c = LocoRewardConfig::paper();
  const double dq = RobotSpec::go1().action_scale;
  const double want = c.weights[4] * kNumJoints * dq * dq * 0.02 * penalty_scale(c, 1);
  EXPECT_NEAR(res.extras.at("reward/r5_action_rate"), want, 1e-9);
}

TEST(LocomotionEnv, R11CountsAJointPastItsStopByMoreThanTheTolerance) {
  // issue #45: the calves driven onto their stops (pd targets far past the range, no margin) rest
  // on them; r11 counts that under the table's rule (any excess) and not with a tolerance past
  // the soft limit's give
  auto r11 = [](double tolerance) {
    LocomotionConfig c = flat_config();
    c.target_margin = -1;  // no clamp: the targets go past the range
    c.rewards.joint_limit_tolerance = tolerance;
    c.rewards.penalty_start = 1.0;
    LocomotionEnv env(c, 1, 3);
    env.hold_command(0, std::array<double, kNumCommands>{0, 0, 0, 0.28, 0});
    std::vector<float> a(kNumJoints, 0.0f);
    for (int l = 0; l < 4; ++l) a[3 * l + 2] = -10.0f;  // calf targets 2.5 rad further folded
    StepResult res;
    double sum = 0;
    for (int t = 0; t < 50; ++t) {
      env.step(a.data(), res);
      if (t >= 25) sum += res.extras.at("reward/r11_joint_limit");
    }
    return sum / 25;
  };
  const double table = r11(0.0), tolerant = r11(0.5);
  EXPECT_LT(table, -0.5 * 10 * 0.02);  // on its stop most steps: -10 dt each
  EXPECT_EQ(tolerant, 0.0);
  ConfigReader bad = ConfigReader::parse("joint_limit_tolerance: -0.1\n", "rewards.yaml");
  EXPECT_THROW(LocoRewardConfig::from_config(bad), Error);
}

TEST(LocomotionEnv, StateRoundTripsCurriculumAndLevels) {
  LocomotionConfig c = small_terrain_config();
  LocomotionEnv a(c, 3, 1), b(c, 3, 2);
  a.place(2, 1, 4);
  EXPECT_EQ(a.level(2), 1);
  b.load_state(a.save_state());
  EXPECT_EQ(b.level(2), 1);
  EXPECT_EQ(b.curriculum().save_state(), a.curriculum().save_state());
  EXPECT_THROW(b.load_state("{not json"), std::exception);
}

// issue #45: a run resumed on a terrain with the obstacle column deals its robots over the six
// columns, each keeping its level
TEST(LocomotionEnv, AResumeOnMoreColumnsDealsTheRobotsOverThem) {
  LocomotionConfig c = small_terrain_config();
  LocomotionEnv five(c, 12, 1);
  five.place(5, 1, 0);
  c.terrain.types.push_back(TerrainType::kObstacles);
  LocomotionEnv six(c, 12, 2);
  six.load_state(five.save_state());
  std::set<int> columns;
  for (int i = 0; i < 12; ++i) {
    columns.insert(six.column(i));
    EXPECT_EQ(six.level(i), five.level(i));
  }
  EXPECT_EQ(columns.size(), 6u);
  EXPECT_EQ(six.column(5), 5);
  // on the same terrain a robot keeps its column
  LocomotionEnv again(c, 12, 3);
  six.place(5, 1, 2);
  again.load_state(six.save_state());
  EXPECT_EQ(again.column(5), 2);
}

// issue #45: the teacher's height scan is of the ground, not of the obstacles' tops; "surface" keeps
// the boxes (v1-v8k's, whose terrain had none)
TEST(LocomotionEnv, TheHeightScanSeesTheGroundUnlessToldToSeeTheBoxes) {
  LocomotionConfig c;
  c.terrain.levels = 1;
  c.terrain.types = {TerrainType::kObstacles};
  c.dr_preset = "none";
  LocomotionEnv probe(c, 1, 1);
  ASSERT_FALSE(probe.terrain().world.boxes.empty());
  const Box wall = probe.terrain().world.boxes.front();  // walls come first
  ASSERT_EQ(wall.kind, BoxKind::kWall);
  // a robot 0.45 m beside the wall's centre, across its face
  const Vec2 across{-std::sin(wall.yaw), std::cos(wall.yaw)};
  const Vec2 at = Vec2(wall.center.x(), wall.center.y()) + (wall.half_extents.y() + 0.45) * across;
  auto scan_of = [&](bool boxes) {
    LocomotionConfig k = c;
    k.scan_boxes = boxes;
    LocomotionEnv env(k, 1, 1);
    env.set_spawn_pose(0, at, wall.yaw);
    std::vector<float> obs(env.obs_layout().size());
    env.observe(obs.data(), nullptr);
    const ObsSlice& s = env.obs_layout().at("height_scan");
    return std::vector<float>(obs.begin() + s.offset, obs.begin() + s.offset + s.size);
  };
  const std::vector<float> ground = scan_of(false), surface = scan_of(true);
  double ground_span = 0, largest_gap = 0;
  for (size_t k = 0; k < ground.size(); ++k) {
    ground_span = std::max(ground_span, std::abs(static_cast<double>(ground[k] - ground[0])));
    largest_gap = std::max(largest_gap, std::abs(static_cast<double>(surface[k] - ground[k])));
  }
  EXPECT_LT(ground_span, 0.05);   // rough flat ground
  EXPECT_GT(largest_gap, 0.3);    // the wall's 0.5 m top, seen by the surface scan only
  EXPECT_THROW(LocomotionConfig::from_config(ConfigReader::parse("height_scan: boxes\n", "env.yaml")), Error);
  EXPECT_FALSE(LocomotionConfig::from_config(ConfigReader::parse("{}\n", "env.yaml")).scan_boxes);
}

TEST(LocomotionEnv, StudentHistoryIsNewestFirstAndTheCriticIsTheTeachersState) {
  LocomotionConfig c = flat_config();
  c.student_history = 3;
  LocomotionEnv env(c, 1, 5);
  const int P = proprioception_layout().size();
  ASSERT_EQ(env.obs_layout().name, "locomotion_student");
  ASSERT_EQ(env.obs_layout().size(), 3 * P + kNumCommands);
  EXPECT_EQ(locomotion_student_history(env.obs_layout()), 3);
  EXPECT_EQ(locomotion_student_history(env.critic_layout()), 0);
  ASSERT_EQ(env.critic_layout(), locomotion_teacher_layout());
  std::vector<float> obs(env.obs_layout().size()), critic(env.critic_layout().size()), frame(P);
  // at an episode's start every frame is the first o_p
  env.observe(obs.data(), critic.data());
  env.sim().proprioception(0, frame.data());
  for (int a = 0; a < 3; ++a) {
    for (int k = 0; k < P; ++k) ASSERT_EQ(obs[a * P + k], frame[k]) << "age " << a;
  }
  for (int k = 0; k < P; ++k) ASSERT_EQ(critic[k], frame[k]);  // the teacher's o_p slot
  // then o_p(t), o_p(t-1), o_p(t-2), with distinct frames (the actions differ per step)
  std::vector<std::vector<float>> seen;
  StepResult res;
  for (int t = 0; t < 4; ++t) {
    std::vector<float> act(kNumJoints, 0.05f * (t + 1));
    env.step(act.data(), res);
    env.sim().proprioception(0, frame.data());
    seen.push_back(frame);
  }
  env.observe(obs.data(), critic.data());
  for (int a = 0; a < 3; ++a) {
    const std::vector<float>& want = seen[seen.size() - 1 - a];
    for (int k = 0; k < P; ++k) ASSERT_EQ(obs[a * P + k], want[k]) << "age " << a << " value " << k;
  }
  EXPECT_NE(seen[3], seen[2]);
  const int c0 = env.obs_layout().at("command").offset;
  for (int k = 0; k < kNumCommands; ++k) EXPECT_FLOAT_EQ(obs[c0 + k], static_cast<float>(env.command(0)[k]));
}

// with the prior on, a zero residual trots when commanded to move and stands when not; the
// previous action in o_p is the whole dq / scale, the trot's, so the policy can read its phase
TEST(LocomotionEnv, TheGaitPriorTrotsUnderAZeroResidual) {
  LocomotionConfig c = flat_config();
  c.gait.enabled = true;
  LocomotionEnv env(c, 2, 7);
  env.hold_command(0, std::array<double, kNumCommands>{0.5, 0, 0, 0.28, 0});
  env.hold_command(1, std::array<double, kNumCommands>{0, 0, 0, 0.28, 0});
  const auto meta = env.metadata();
  ASSERT_EQ(meta.count("gait"), 1u);
  EXPECT_TRUE(GaitPrior::from_json(meta.at("gait"), "env").enabled);
  std::vector<float> zeros(2 * kNumJoints, 0.0f);
  const int d = env.obs_layout().size();
  const int pa = proprioception_layout().at("previous_action").offset;
  std::vector<float> obs(2 * d);
  StepResult res;
  std::array<double, 2> lo{1e9, 1e9}, hi{-1e9, -1e9};
  double prev_thigh_max = 0;
  for (int t = 0; t < 100; ++t) {
    env.step(zeros.data(), res);
    env.observe(obs.data(), nullptr);
    for (int i = 0; i < 2; ++i) {
      ASSERT_FALSE(res.terminated[i]) << "robot " << i << " step " << t;
      const double q = env.sim().data(i)->qpos[env.sim().model().index().qpos[1]];  // FL thigh
      if (t >= 25) lo[i] = std::min(lo[i], q), hi[i] = std::max(hi[i], q);
    }
    prev_thigh_max = std::max(prev_thigh_max, static_cast<double>(std::abs(obs[pa + 1])));
    EXPECT_EQ(obs[d + pa + 1], 0.0f);  // the standing robot's trot has gain 0
  }
  EXPECT_GT(hi[0] - lo[0], 0.4);  // trotting: most of the 0.7 rad swing
  EXPECT_LT(hi[1] - lo[1], 0.05);  // standing
  // the thigh's swing at 0.5 m/s: stride x 0.5 rad
  EXPECT_NEAR(prev_thigh_max, c.gait.trot.stride * 0.5 / RobotSpec::go1().action_scale, 0.05);
}

}  // namespace
}  // namespace hipan
