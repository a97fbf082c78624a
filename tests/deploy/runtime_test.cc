// issue #48: the on-board runtime's rates, its goal's life (reached, timed out, stopped) and what
// it does with bad input: each refused with a reason, the robot kept at a safe stand, never a crash.
// The shipped low-level student runs in it; the high level is a test's, which records its frames.
#include "hipan/deploy/runtime.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hipan/core/error.h"
#include "hipan/core/files.h"

namespace hipan {
namespace {

// walks forward, and keeps what it was given
struct RecordingPolicy : HighLevelPolicy {
  int resets{0};
  std::vector<HighLevelFrame> frames;
  Command command{0.5, 0, 0, 0.30, 0};
  void reset(const Vec3&, Vec2) override { ++resets; }
  Command act(const HighLevelFrame& f) override {
    frames.push_back(f);
    frames.back().depth = nullptr;  // not kept past the step
    return command;
  }
};

struct Rig {
  RecordingPolicy* policy{nullptr};
  std::unique_ptr<OnboardRuntime> runtime;
  double now{0};
  double x{0}, y{0}, yaw{0};
  int stamp{0};
  explicit Rig(RuntimeConfig config = RuntimeConfig::load_default()) {
    config.safety.soft_start_s = 0.1;
    auto p = std::make_unique<RecordingPolicy>();
    policy = p.get();
    const auto dir = repository_dir() / "models" / "lowlevel";
    runtime = std::make_unique<OnboardRuntime>(
        config, LowLevelController::load(1, (dir / "student.safetensors").string(), (dir / "motion_estimator.safetensors").string()),
        std::move(p));
  }
  // every input fresh, then one tick
  const JointCommand& tick(bool depth = true, bool odometry = true) {
    const RobotSpec& r = RobotSpec::go1();
    ++stamp;
    runtime->on_joints(r.q0, {}, {30, 30, 30, 30}, stamp, now);
    runtime->on_imu(0.0, 0.0, {0, 0, 0}, stamp, now);
    if (depth && stamp % 6 == 0) runtime->on_depth(std::vector<float>(8 * 6, 2.0f), 8, 6, stamp, now);
    if (odometry) runtime->on_odometry(x, y, yaw, {0, 0, 0}, stamp, now);
    const JointCommand& c = runtime->tick(now);
    now += 0.005;
    return c;
  }
  void run(double seconds, bool depth = true, bool odometry = true) {
    for (int k = 0; k < static_cast<int>(std::lround(seconds / 0.005)); ++k) tick(depth, odometry);
  }
};

TEST(Runtime, TheLevelsRunAtTheirRatesAndTheFrameHoldsTheGoalInTheBodyFrame) {
  Rig rig;
  rig.run(0.5);  // the soft start
  EXPECT_EQ(rig.runtime->status().safety, SafetyMode::kRun) << rig.runtime->status().safety_reason;
  rig.yaw = kPi / 2;
  rig.tick();
  ASSERT_TRUE(rig.runtime->set_goal({3.0, 2.0}, rig.now).ok);
  EXPECT_EQ(rig.policy->resets, 1);
  const auto before = rig.runtime->status();
  rig.run(1.0);
  const auto& after = rig.runtime->status();
  EXPECT_EQ(after.ticks - before.ticks, 200);
  EXPECT_EQ(after.low_level_steps - before.low_level_steps, 50);
  EXPECT_EQ(after.high_level_steps - before.high_level_steps, 10);
  EXPECT_EQ(after.goal, GoalStatus::kNavigating);
  EXPECT_EQ(after.command[0], 0.5);
  // facing +y from the origin, a goal at (3, 2) lies 2 m ahead and 3 m to the right
  ASSERT_FALSE(rig.policy->frames.empty());
  const HighLevelFrame& f = rig.policy->frames.back();
  EXPECT_NEAR(f.input.goal_body.x(), 2.0, 1e-9);
  EXPECT_NEAR(f.input.goal_body.y(), -3.0, 1e-9);
  EXPECT_EQ(f.width, 8);
  EXPECT_EQ(f.input.previous[0], 0.5);  // c_{t-1}: its own last command
  EXPECT_EQ(rig.policy->frames.front().input.previous[0], 0.0);  // the first: a stand
  EXPECT_EQ(rig.runtime->status().refused_inputs, 0);
  // the latency: the frame's age at each step (a frame every 6 ticks, 30 ms) plus the compute
  const LatencySummary l = rig.runtime->latency();
  EXPECT_EQ(l.steps, rig.runtime->status().high_level_steps);
  EXPECT_GE(l.median_ms, 0.0);
  EXPECT_LE(l.p99_ms, 30.0 + 5.0);
  EXPECT_LE(l.compute_median_ms, l.median_ms + 1e-9);
}

TEST(Runtime, NothingIsCommandedBeforeTheRobotIsMeasuredAndTheSoftStartBeginsWhereItStands) {
  Rig rig;
  for (int k = 0; k < 10; ++k) EXPECT_FALSE(rig.runtime->tick(0.005 * k).send);
  EXPECT_EQ(rig.runtime->status().ticks, 0);
  EXPECT_EQ(rig.runtime->status().safety_reason, "waiting for the joint state and the imu");
  // measured lying folded: the first targets are the folded joints, not a jump towards q0
  std::array<double, kNumJoints> folded{};
  for (int leg = 0; leg < 4; ++leg) folded[3 * leg] = 0, folded[3 * leg + 1] = 1.2, folded[3 * leg + 2] = -2.6;
  rig.runtime->on_joints(folded, {}, {}, 1, 0.05);
  rig.runtime->on_imu(0, 0, {0, 0, 0}, 1, 0.05);
  const JointCommand& c = rig.runtime->tick(0.05);
  EXPECT_TRUE(c.send);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_NEAR(c.q[j], folded[j], 1e-9) << "joint " << j;
}

TEST(Runtime, AGoalIsReachedTimesOutOrIsStoppedAndTheRobotStands) {
  Rig rig;
  rig.run(0.3);
  ASSERT_TRUE(rig.runtime->set_goal({1.0, 0.0}, rig.now).ok);
  rig.run(0.2);
  rig.x = 0.9;  // within 0.2 m
  rig.run(0.2);
  EXPECT_EQ(rig.runtime->status().goal, GoalStatus::kReached);
  EXPECT_EQ(rig.runtime->status().command[0], 0.0);
  // the time limit: 30 s + 8 s/m x 2 m (from x = 0.9)
  ASSERT_TRUE(rig.runtime->set_goal({2.9, 0.0}, rig.now).ok);
  rig.run(46.5);
  EXPECT_EQ(rig.runtime->status().goal, GoalStatus::kTimedOut) << rig.runtime->status().reason;
  ASSERT_TRUE(rig.runtime->set_goal({2.9, 0.0}, rig.now).ok);
  rig.run(0.2);
  rig.runtime->stop("operator");
  rig.run(0.2);
  EXPECT_EQ(rig.runtime->status().goal, GoalStatus::kStopped);
  EXPECT_EQ(rig.runtime->status().reason, "operator");
  EXPECT_EQ(rig.runtime->status().command[0], 0.0);
  EXPECT_EQ(rig.runtime->status().safety, SafetyMode::kRun);
}

TEST(Runtime, BadInputIsRefusedWithItsReasonAndTheRobotStaysSafe) {
  Rig rig;
  rig.run(0.3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto refused = [&](const std::string& what) {
    const RuntimeStatus& s = rig.runtime->status();
    return s.last_refusal.rfind(what, 0) == 0;
  };
  // goals: not finite, too far
  EXPECT_FALSE(rig.runtime->set_goal({nan, 1.0}, rig.now).ok);
  EXPECT_TRUE(refused("goal"));
  EXPECT_FALSE(rig.runtime->set_goal({40.0, 0.0}, rig.now).ok);
  EXPECT_EQ(rig.runtime->status().goal, GoalStatus::kIdle);
  // a joint state with a nan, an imu sample out of order, a depth frame of another size
  const int64_t before = rig.runtime->status().refused_inputs;
  std::array<double, kNumJoints> q = RobotSpec::go1().q0;
  q[4] = nan;
  rig.runtime->on_joints(q, {}, {}, 1e9, rig.now);
  EXPECT_TRUE(refused("joint state: not finite"));
  rig.runtime->on_imu(0, 0, {0, 0, 0}, 1, rig.now);
  EXPECT_TRUE(refused("imu"));
  rig.runtime->on_depth(std::vector<float>(10, 1.0f), 5, 2, 1e9, rig.now);
  EXPECT_TRUE(refused("depth: the image changed size"));
  rig.runtime->on_depth(std::vector<float>(10, 1.0f), 8, 6, 1e9 + 1, rig.now);
  EXPECT_TRUE(refused("depth: 10 values"));
  EXPECT_EQ(rig.runtime->status().refused_inputs - before, 4);
  rig.run(0.2);
  EXPECT_EQ(rig.runtime->status().safety, SafetyMode::kRun);
  // odometry lost while navigating: the high level stands, the goal kept; back, it goes on
  ASSERT_TRUE(rig.runtime->set_goal({3.0, 0.0}, rig.now).ok);
  rig.run(0.2);
  EXPECT_EQ(rig.runtime->status().command[0], 0.5);
  rig.run(0.5, true, false);
  EXPECT_EQ(rig.runtime->status().goal, GoalStatus::kNavigating);
  EXPECT_EQ(rig.runtime->status().command[0], 0.0);
  EXPECT_NE(rig.runtime->status().reason.find("odometry stale"), std::string::npos);
  rig.run(0.2);
  EXPECT_EQ(rig.runtime->status().command[0], 0.5);
  // depth lost while navigating: a stand, then the safety layer's hold and damp
  rig.run(0.25, false);
  EXPECT_EQ(rig.runtime->status().command[0], 0.0);
  EXPECT_EQ(rig.runtime->status().safety, SafetyMode::kHold);
  EXPECT_EQ(rig.runtime->status().safety_reason, "depth stale");
  rig.run(1.2, false);
  EXPECT_EQ(rig.runtime->status().safety, SafetyMode::kDamp);
  EXPECT_EQ(rig.runtime->tick(false).kp, 0.0);
}

TEST(Runtime, ItsConfigIsReadAndRefusedByName) {
  const RuntimeConfig d = RuntimeConfig::load_default();
  EXPECT_EQ(d.low_level_every, 4);
  EXPECT_EQ(d.high_level_every, 20);
  EXPECT_EQ(d.safety.tilt_limit, SafetyConfig::load_default().tilt_limit);
  EXPECT_THROW(RuntimeConfig::from_config(ConfigReader::parse("high_level_every: 10\nlow_level_every: 4\n", "t")), Error);
  EXPECT_THROW(RuntimeConfig::from_config(ConfigReader::parse("tick_hz: 200\nrates: 3\n", "t")), Error);
}

}  // namespace
}  // namespace hipan
