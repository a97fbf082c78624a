#include "hipan/tasks/locomotion_eval.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "hipan/core/error.h"
#include "hipan/rl/safetensors.h"
#include "../test_dirs.h"

namespace hipan {
namespace {

namespace fs = std::filesystem;

// a teacher-layout policy whose action is always `action`: at 0 the pd targets stay at the stance
// and it stands
PolicyFile constant_policy(const fs::path& path, float action) {
  const ObsLayout layout = locomotion_teacher_layout();
  const int d = layout.size();
  SafetensorsFile f;
  auto add = [&](const std::string& name, std::vector<int64_t> shape, float value) {
    NamedTensor t;
    t.name = name;
    t.shape = shape;
    int64_t n = 1;
    for (int64_t s : shape) n *= s;
    t.data.assign(n, value);
    f.tensors.push_back(t);
  };
  add("actor.0.weight", {kNumJoints, d}, 0.0f);
  add("actor.0.bias", {kNumJoints}, action);
  add("obs_norm.mean", {d}, 0.0f);
  add("obs_norm.var", {d}, 1.0f);
  nlohmann::json slices = nlohmann::json::array();
  for (const auto& s : layout.slices) slices.push_back({{"name", s.name}, {"offset", s.offset}, {"size", s.size}});
  f.metadata["format"] = "hipan-policy/1";
  f.metadata["task"] = "locomotion";
  f.metadata["architecture"] = nlohmann::json({{"type", "mlp_gaussian"}, {"activation", "elu"}, {"obs_dim", d},
                                               {"action_dim", kNumJoints}, {"layers", 1}})
                                   .dump();
  f.metadata["obs_layout"] = nlohmann::json({{"name", layout.name}, {"slices", slices}}).dump();
  f.metadata["normalizer"] = R"({"enabled": true, "eps": 0.01})";
  f.metadata["command_ranges"] = R"({"vx": [0.4, 0.8]})";
  save_safetensors(f, path);
  return PolicyFile::load(path);
}

// the sweep of a constant policy, without randomisation
LocoEvalResult evaluate_constant(const std::string& name, float action, int episodes, double seconds) {
  const testing::TempDir dir("loco_eval");
  LocoEvalConfig c;
  c.dr = "none";
  c.episodes = episodes;
  c.episode_s = seconds;
  return evaluate_locomotion(constant_policy(dir / (name + ".safetensors"), action), c);
}

TEST(LocomotionEval, GainsBySideShowAWalkerThatIsFastOneWayOnly) {
  // v8i's shape: backwards tracked, forwards saturated at 0.2 m/s
  std::vector<HoldRecord> holds;
  for (double c : {-1.2, -0.8, -0.4, 0.4, 0.8, 1.2}) {
    HoldRecord h;
    h.channel = kCmdVx;
    h.command[kCmdVx] = c;
    h.achieved[kCmdVx] = c < 0 ? c : std::min(c, 0.2);
    holds.push_back(h);
  }
  HoldRecord other;  // a hold of another channel does not count
  other.channel = kCmdVy, other.command[kCmdVx] = 5.0;
  holds.push_back(other);
  const HoldGains g = hold_gains(holds, kCmdVx, 0.0);
  EXPECT_NEAR(g.below, 1.0, 1e-12);
  // through the origin: (0.4 * 0.2 + 0.8 * 0.2 + 1.2 * 0.2) / (0.16 + 0.64 + 1.44) = 0.2142857
  EXPECT_NEAR(g.above, 0.48 / 2.24, 1e-12);
  EXPECT_GT(g.overall, 0.6);  // the overall slope hides it
  // one side only, or none
  EXPECT_EQ(hold_gains({holds[0], holds[1]}, kCmdVx, 0.0).above, 0.0);
  EXPECT_EQ(hold_gains({}, kCmdVx, 0.0).overall, 0.0);
}

TEST(LocomotionEval, TheRollRateSweepGivesAFallRatePerRate) {
  const testing::TempDir dir("roll_rate_sweep");
  LocoEvalConfig c;
  c.calibration.roll_rates = {0.0, 4.0};
  c.calibration.roll_rate_robots = 2;
  c.calibration.roll_rate_hold_s = 1.0;
  const RollRateHazard h = calibrate_roll_rate(constant_policy(dir / "stand.safetensors", 0.0f), c);
  EXPECT_EQ(h.rates, c.calibration.roll_rates);
  ASSERT_EQ(h.fall_rate.size(), 2u);
  for (double f : h.fall_rate) {
    EXPECT_TRUE(std::isfinite(f));
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 2.0 / (2 * 1.0) * 50);  // at most one fall per robot and step
  }
  EXPECT_DOUBLE_EQ(h.amplitude, c.calibration.roll_amplitude);
}

TEST(LocomotionEval, ARewardMarginIsNoneForAPolicyThatIgnoresItsCommand) {
  // `hipan eval reward-margin`: a policy that stands whatever it is told earns the same walking as
  // standing, and standing's r1 is the kernel at zero speed against the held one
  const testing::TempDir dir("loco_margin");
  const PolicyFile stand = constant_policy(dir / "stand.safetensors", 0.0f);
  LocomotionConfig env;
  env.dr_preset = "none";
  MarginConfig mc;
  mc.commands = {0.5};
  mc.turns = {1.0};  // and a turn on the spot (issue #45)
  mc.robots = 4;
  mc.seconds = 2.0;
  const std::vector<MarginRow> rows = reward_margins(stand, env, mc);
  ASSERT_EQ(rows.size(), 4u);  // flat, then the terrain: the walk, then the turn
  EXPECT_FALSE(rows[0].terrain);
  EXPECT_FALSE(rows[1].terrain);
  EXPECT_TRUE(rows[2].terrain);
  EXPECT_EQ(rows[1].turn, 1.0);
  EXPECT_EQ(rows[1].command, 0.0);
  // w1 e^(-|0.5| / sigma) dt, dt the default physics' 4 x 0.005 s; w2 e^(-|1.0| / sigma) dt
  const double r1 = env.rewards.weights[0] * std::exp(-0.5 / env.rewards.sigma[0]) * 0.02;
  const double r2 = env.rewards.weights[1] * std::exp(-1.0 / env.rewards.sigma[1]) * 0.02;
  for (const MarginRow& r : rows) {
    const char* key = r.turn != 0.0 ? "r2_yaw_rate" : "r1_velocity";
    const double earned = r.turn != 0.0 ? r2 : r1;
    EXPECT_NEAR(r.standing.at(key), earned, 1e-12);
    EXPECT_NEAR(r.walking.at(key), earned, 0.25 * earned);  // it stood: the spawn's settling and sway
    EXPECT_NEAR(r.margin(), 0.0, 0.05);
    EXPECT_GT(r.walking.at("total"), 0.0);
  }
}

TEST(LocomotionEval, AHeightRowPaysAPolicyThatIgnoresTheHeightWhatTheTallWalkEarns) {
  // issue #45 (r3's pull): a height row walks a held stance height against the tall walk, whose r3
  // is the kernel at its own held height against the row's. A policy that stands whatever it is
  // told holds the same height in both, so the two earn the same and the margin is nil
  const testing::TempDir dir("loco_margin_h");
  const PolicyFile stand = constant_policy(dir / "stand.safetensors", 0.0f);
  LocomotionConfig env;
  env.dr_preset = "none";
  env.rewards.squared_posture_kernels = true;
  env.rewards.sigma[2] = 0.01;
  MarginConfig mc;
  mc.commands = {};
  mc.heights = {0.16};
  mc.robots = 4;
  mc.seconds = 2.0;
  const std::vector<MarginRow> rows = reward_margins(stand, env, mc);
  ASSERT_EQ(rows.size(), 2u);  // flat, then the terrain
  for (const MarginRow& r : rows) {
    EXPECT_EQ(r.height, 0.16);
    EXPECT_EQ(r.command, mc.height_speed);
    EXPECT_GT(r.achieved_height, 0.2);  // it stood at its stance, not at the 0.16 it was told
    EXPECT_LT(r.achieved_height, 0.4);
    // what standing at the held height earns against 0.16, up to the first half's settling
    const double earned =
        env.rewards.weights[2] * std::exp(-std::pow(0.16 - r.achieved_height, 2) / 0.01) * 0.02;
    EXPECT_NEAR(r.standing.at("r3_height"), r.walking.at("r3_height"), 0.1 * earned);
    EXPECT_NEAR(r.walking.at("r3_height"), earned, 0.1 * earned);
    EXPECT_NEAR(r.margin(), 0.0, 0.05);
  }
}

TEST(LocomotionEval, AStandingPolicyHasZeroGainAndTheCommandsRmsAsItsError) {
  // robot i starts on channel i: every channel is varied once per 5 s hold
  const LocoEvalResult r = evaluate_constant("stand", 0.0f, 5, 10.0);
  EXPECT_EQ(r.fall_rate, 0.0);
  EXPECT_NEAR(r.ranges[kCmdVx][0], 0.4, 1e-12);  // the file's reached range
  // vx commands lie in [0.4, 0.8]: standing gives an error of at least 0.4 on those holds, but the
  // gain says what happened: nothing follows the command
  EXPECT_LT(std::abs(r.gain[kCmdVx]), 0.15);
  double vx_holds = 0;
  for (const auto& h : r.holds) {
    if (h.channel == kCmdVx) {
      EXPECT_GE(h.command[kCmdVx], 0.4);
      EXPECT_NEAR(h.achieved[kCmdVx], 0.0, 0.05);
      ++vx_holds;
    }
  }
  EXPECT_EQ(vx_holds, 2);
  EXPECT_GT(r.rmse[kCmdVx], 0.4 * std::sqrt(1.0 / 5));  // one hold in five varies vx
}

TEST(LocomotionEval, EveryFallIsRecordedWithTheHoldItFellUnder) {
  // every target at the far end of its joint range: the legs fold and the robot goes down
  const LocoEvalResult r = evaluate_constant("fold", 10.0f, 4, 6.0);
  ASSERT_GT(r.fall_rate, 0.0);
  EXPECT_EQ(static_cast<int>(r.falls.size()), static_cast<int>(std::lround(r.fall_rate * 4)));
  for (const auto& f : r.falls) {
    EXPECT_GT(f.t, 0.0);
    EXPECT_LE(f.t, 6.0);
    ASSERT_GE(f.channel, 0);
    ASSERT_LT(f.channel, kNumCommands);
    // the other channels sit at the nominal command; the varied one lies in its reached range
    EXPECT_GE(f.command[f.channel], r.ranges[f.channel][0]);
    EXPECT_LE(f.command[f.channel], r.ranges[f.channel][1]);
    for (int k = 0; k < kNumCommands; ++k) {
      if (k != f.channel) {
        EXPECT_EQ(f.command[k], CurriculumConfig{}.start[k]) << k;
      }
    }
  }
}

}  // namespace
}  // namespace hipan

namespace hipan {

// issue #23: the calibration's numbers live in configs/calibration.yaml, equal to the code's defaults
TEST(Calibration, ItsConfigFileHoldsTheDefaultsAndRefusesMalformedGrids) {
  const CalibrationConfig file = CalibrationConfig::load_default(), code;
  EXPECT_EQ(file.rest_s, code.rest_s);
  EXPECT_EQ(file.step_s, code.step_s);
  EXPECT_EQ(file.step_robots, code.step_robots);
  EXPECT_EQ(file.step_sizes, code.step_sizes);
  EXPECT_EQ(file.accel_margin, code.accel_margin);
  EXPECT_EQ(file.heights, code.heights);
  EXPECT_EQ(file.rolls, code.rolls);
  EXPECT_EQ(file.posture_robots, code.posture_robots);
  EXPECT_EQ(file.hold_s, code.hold_s);
  EXPECT_EQ(file.settle_s, code.settle_s);
  EXPECT_EQ(file.stand_share, code.stand_share);
  EXPECT_EQ(file.vx, code.vx);
  EXPECT_EQ(file.wz, code.wz);
  auto read = [](const std::string& yaml) { return CalibrationConfig::from_config(ConfigReader::parse(yaml, "c.yaml")); };
  EXPECT_EQ(read("posture:\n  heights: [0.2, 0.3]\n").heights, (std::vector<double>{0.2, 0.3}));
  EXPECT_THROW(read("posture:\n  heights: [0.3, 0.2]\n"), Error);
  EXPECT_THROW(read("posture:\n  rolls: []\n"), Error);
  EXPECT_THROW(read("step:\n  sizes: [0, 1]\n"), Error);
  EXPECT_THROW(read("posture:\n  hold_s: 1.0\n  settle_s: 2.0\n"), Error);
}

}  // namespace hipan
