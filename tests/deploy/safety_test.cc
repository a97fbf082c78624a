// the safety layer (issue #48): one test per rule, on the go1's spec.
#include "hipan/deploy/safety.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hipan/core/error.h"

namespace hipan {
namespace {

const RobotSpec& go1() { return RobotSpec::go1(); }

// every input fresh at `now`, the robot standing at q0, the low level asking for `target`
SafetyInput fresh(double now, const std::array<double, kNumJoints>& target) {
  SafetyInput in;
  in.now = now;
  in.q = go1().q0;
  in.joints_at = in.imu_at = in.depth_at = in.command_at = now;
  in.has_target = true;
  in.target = target;
  return in;
}

// a layer already through its soft start, at time 3 s
SafetyLayer running(const SafetyConfig& c = {}) {
  SafetyLayer s(c);
  for (int k = 0; k <= 500; ++k) s.step(fresh(k * 5 / 1000.0, go1().q0));  // to 2.5 s exactly
  EXPECT_EQ(s.mode(), SafetyMode::kRun);
  return s;
}

TEST(Safety, SoftStartGoesFromTheMeasuredJointsToTheStanceOverItsTime) {
  SafetyLayer s;
  std::array<double, kNumJoints> lying{};
  for (int l = 0; l < 4; ++l) lying[3 * l] = 0, lying[3 * l + 1] = 1.2, lying[3 * l + 2] = -2.7;
  auto in = fresh(10.0, go1().q0);  // the policy's target is ignored until the start is done
  in.q = lying;
  EXPECT_EQ(s.step(in).mode, SafetyMode::kSoftStart);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_DOUBLE_EQ(s.last().target[j], lying[j]);  // no jump
  in.now = in.joints_at = in.imu_at = in.depth_at = in.command_at = 11.0;
  s.step(in);
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_NEAR(s.last().target[j], 0.5 * (lying[j] + go1().q0[j]), 0.06) << j;  // half way (rate-limited)
  }
  EXPECT_EQ(s.mode(), SafetyMode::kSoftStart);
  for (double t = 11.0; t <= 12.01; t += 0.005) {
    in.now = in.joints_at = in.imu_at = in.depth_at = in.command_at = t;
    s.step(in);
  }
  EXPECT_EQ(s.mode(), SafetyMode::kRun);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_NEAR(s.last().target[j], go1().q0[j], 1e-9);
}

TEST(Safety, TargetsStayInsideTheJointRange) {
  SafetyLayer s = running();
  auto want = go1().q0;
  want[1] = 9.0, want[2] = -9.0;  // far outside thigh and calf ranges
  for (double t = 2.505; t < 4; t += 0.005) {
    auto in = fresh(t, want);
    in.q[1] = 4.45, in.q[2] = -2.76;  // the joints near their bounds: the torque bound stays out of it
    s.step(in);
  }
  EXPECT_NEAR(s.last().target[1], go1().q_max[1] - 0.05, 1e-12);
  EXPECT_NEAR(s.last().target[2], go1().q_min[2] + 0.05, 1e-12);
  EXPECT_EQ(s.last().clamped, 2);
}

TEST(Safety, TargetsMoveNoFasterThanTheRateLimit) {
  SafetyLayer s = running();
  auto want = go1().q0;
  want[0] += 0.5;
  s.step(fresh(2.51, want));  // 5 ms after the last tick
  EXPECT_NEAR(s.last().target[0], go1().q0[0] + 10.0 * (2.51 - 2.5), 1e-9);  // 10 rad/s x 10 ms
  EXPECT_EQ(s.last().rate_limited, 1);
}

TEST(Safety, ThePdTorqueStaysWithinTheMotorsLimits) {
  SafetyConfig c;
  c.max_target_rate = 1e6;  // the torque bound alone
  SafetyLayer s = running(c);
  auto want = go1().q0;
  want[2] = go1().q0[2] - 1.2;  // 20 N m/rad x 1.2 rad = 24 N m: within the calf's 35.55
  want[1] = go1().q0[1] + 1.5;  // 30 N m: beyond the thigh's 23.7
  const SafetyOutput& o = s.step(fresh(2.505, want));
  EXPECT_NEAR(o.target[2], want[2], 1e-12);
  EXPECT_NEAR(o.kp * (o.target[1] - go1().q0[1]), 23.7, 1e-9);
  EXPECT_EQ(o.torque_limited, 1);
}

TEST(Safety, AStaleInputHoldsTheStanceThenDamps) {
  for (const char* what : {"joint state", "imu", "depth", "command", "no target"}) {
    SafetyLayer s = running();
    auto want = go1().q0;
    want[0] += 0.02;
    auto in = fresh(2.6, want);
    const double t0 = 2.6;
    for (double t = t0; t < t0 + 2; t += 0.005) {
      in.now = t;
      // the one input stops arriving at t0 (the others stay fresh)
      in.joints_at = std::string(what) == "joint state" ? t0 : t;
      in.imu_at = std::string(what) == "imu" ? t0 : t;
      in.depth_at = std::string(what) == "depth" ? t0 : t;
      in.command_at = std::string(what) == "command" ? t0 : t;
      in.has_target = std::string(what) != "no target";
      s.step(in);
      if (t > t0 + 0.5 && t < t0 + 1.0) {
        ASSERT_EQ(s.mode(), SafetyMode::kHold) << what << " at " << t;
        EXPECT_NEAR(s.last().target[0], go1().q0[0], 1e-9) << what;  // the stance, not the policy's
      }
    }
    EXPECT_EQ(s.mode(), SafetyMode::kDamp) << what;
    EXPECT_EQ(s.last().kp, 0.0);
    EXPECT_GT(s.last().kd, 0.0);
    EXPECT_NE(s.last().reason.find("damped"), std::string::npos) << s.last().reason;
    // latched: fresh inputs do not bring the policy back, a reset does (through a soft start)
    s.step(fresh(5.0, want));
    EXPECT_EQ(s.mode(), SafetyMode::kDamp) << what;
    s.reset();
    EXPECT_EQ(s.step(fresh(5.1, want)).mode, SafetyMode::kSoftStart);
  }
}

TEST(Safety, InputsBackWithinTheHoldGiveThePolicyBack) {
  SafetyLayer s = running();
  auto in = fresh(2.6, go1().q0);
  in.depth_at = 2.2;  // 400 ms old
  EXPECT_EQ(s.step(in).mode, SafetyMode::kHold);
  EXPECT_EQ(s.last().reason, "depth stale");
  EXPECT_EQ(s.step(fresh(2.7, go1().q0)).mode, SafetyMode::kRun);
}

TEST(Safety, ATiltBeyondTheBoundDampsAndStaysDamped) {
  SafetyLayer s = running();
  auto in = fresh(2.6, go1().q0);
  in.pitch = -0.9;
  EXPECT_EQ(s.step(in).mode, SafetyMode::kDamp);
  EXPECT_NE(s.last().reason.find("tilt"), std::string::npos);
  EXPECT_EQ(s.last().kp, 0.0);
  EXPECT_EQ(s.step(fresh(2.7, go1().q0)).mode, SafetyMode::kDamp);  // level again: still damped
  // a roll during the soft start damps too
  SafetyLayer t;
  auto r = fresh(0, go1().q0);
  r.roll = 1.0;
  EXPECT_EQ(t.step(r).mode, SafetyMode::kDamp);
}

TEST(Safety, ADryRunComputesEverythingAndCommandsNothing) {
  SafetyConfig c;
  c.dry_run = true;
  SafetyLayer dry = running(c), live = running();
  auto want = go1().q0;
  want[4] += 0.3;
  const SafetyOutput& d = dry.step(fresh(2.6, want));
  const SafetyOutput& l = live.step(fresh(2.6, want));
  EXPECT_FALSE(d.send);
  EXPECT_TRUE(l.send);
  EXPECT_EQ(d.target, l.target);
  EXPECT_EQ(d.mode, l.mode);
}

TEST(Safety, ANonFiniteTargetKeepsTheLastOne) {
  SafetyLayer s = running();
  auto want = go1().q0;
  want[3] = std::nan("");
  const SafetyOutput& o = s.step(fresh(2.505, want));
  EXPECT_TRUE(std::isfinite(o.target[3]));
  EXPECT_NEAR(o.target[3], go1().q0[3], 1e-12);
}

TEST(Safety, TheShippedBoundsLoadAndBadOnesAreRefusedByName) {
  const SafetyConfig c = SafetyConfig::load_default();
  EXPECT_DOUBLE_EQ(c.joints_stale_s, 0.02);
  EXPECT_DOUBLE_EQ(c.depth_stale_s, 0.2);
  try {
    SafetyConfig::from_config(ConfigReader::parse("torque_fraction: 1.5\n", "safety.yaml"));
    ADD_FAILURE() << "a torque fraction over 1 was taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("torque_fraction"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SafetyConfig::from_config(ConfigReader::parse("tilt_limt: 0.5\n", "safety.yaml")), Error);
}

}  // namespace
}  // namespace hipan
