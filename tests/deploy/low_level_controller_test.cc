#include "hipan/deploy/low_level_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>

#include "hipan/core/error.h"
#include "hipan/core/math.h"
#include "hipan/core/rng.h"
#include "hipan/rl/policy_file.h"
#include "hipan/world/family.h"

namespace hipan {

// issue #23: a policy's layers point into its own tensors, so it moves and never copies (a copy's
// pointers would outlive the original's tensors)
static_assert(!std::is_copy_constructible_v<PolicyFile> && !std::is_copy_assignable_v<PolicyFile>);
namespace {

constexpr int P = 57;  // o_p

std::filesystem::path lowlevel_dir() { return config_dir().parent_path() / "models" / "lowlevel"; }

TEST(GaitPrior, GainRisesWithTheCommandAndTheJsonRoundTrips) {
  GaitPrior g;
  EXPECT_EQ(g.gain({0.5, 0, 0, 0.28, 0}), 0.0);  // disabled
  EXPECT_EQ(g.to_json(), "{}");
  g.enabled = true;
  EXPECT_EQ(g.gain({0, 0, 0, 0.28, 0}), 0.0);  // standing still: no trot
  EXPECT_NEAR(g.gain({0.06, 0.08, 0, 0.28, 0}), 0.5, 1e-12);  // 0.1 m/s of 0.2
  EXPECT_NEAR(g.gain({0, 0, -0.1, 0.28, 0}), 0.25, 1e-12);    // 0.1 rad/s of 0.4
  EXPECT_EQ(g.gain({1.2, 0, 0, 0.28, 0}), 1.0);
  g.trot.frequency = 2.5, g.full_speed = 0.3;
  const GaitPrior back = GaitPrior::from_json(g.to_json(), "test");
  EXPECT_TRUE(back.enabled);
  EXPECT_EQ(back.trot.frequency, 2.5);
  EXPECT_EQ(back.full_speed, 0.3);
  EXPECT_EQ(back.to_json(), g.to_json());
  EXPECT_FALSE(GaitPrior::from_json("{}", "test").enabled);
  EXPECT_THROW(GaitPrior::from_json(R"({"frequency": 2})", "test"), Error);
  std::string zero = g.to_json();
  zero.replace(zero.find("\"frequency\":2.5"), 15, "\"frequency\":0.0");
  EXPECT_THROW(GaitPrior::from_json(zero, "test"), Error);
}

// the code path LocomotionEnv::step ran before the controller existed (2026-12-15), kept here
// verbatim in its arithmetic: clip, add the prior's dq / scale, advance the phase, clamp
void old_action_path(const GaitPrior& gait, double clip, double margin, double dt, double* phase,
                     const std::array<double, kNumCommands>& cmd, const float* action, float* out) {
  for (int j = 0; j < kNumJoints; ++j) out[j] = std::clamp(action[j], static_cast<float>(-clip), static_cast<float>(clip));
  const double scale = RobotSpec::go1().action_scale;
  if (gait.enabled) {
    const double advance = 2 * kPi * gait.trot.frequency * dt;
    std::array<double, kNumJoints> q{};
    gait.offsets(*phase, cmd, q.data());
    for (int j = 0; j < kNumJoints; ++j) out[j] += static_cast<float>(q[j] / scale);
    *phase = std::fmod(*phase + advance, 2 * kPi);
  }
  if (margin >= 0) RobotSpec::go1().clamp_to_joint_range(out, 1, margin);
}

// the old history ring: head advances, the frame is written there; at an episode's start every
// frame is the first; the observation reads ages 0..H-1 then the command
struct OldHistory {
  int H, head{0};
  std::vector<float> ring;
  explicit OldHistory(int h) : H(h), ring(static_cast<size_t>(h) * P) {}
  void record(const float* o, bool fill) {
    head = (head + 1) % H;
    float* frame = ring.data() + static_cast<size_t>(head) * P;
    std::copy(o, o + P, frame);
    if (fill) {
      for (int k = 0; k < H; ++k) {
        if (k != head) std::copy(frame, frame + P, ring.data() + static_cast<size_t>(k) * P);
      }
    }
  }
  void obs(const std::array<double, kNumCommands>& cmd, float* out) const {
    for (int age = 0; age < H; ++age) {
      const int k = ((head - age) % H + H) % H;
      std::copy(ring.begin() + static_cast<size_t>(k) * P, ring.begin() + static_cast<size_t>(k + 1) * P,
                out + static_cast<size_t>(age) * P);
    }
    for (int c = 0; c < kNumCommands; ++c) out[static_cast<size_t>(H) * P + c] = static_cast<float>(cmd[c]);
  }
};

// on fixed random states and actions, over many steps and episode restarts, with and without the
// gait prior: the controller's offsets and observations equal the old code path's, bit for bit
TEST(LowLevelController, EqualsTheOldCodePathBitForBit) {
  for (const bool gait_on : {false, true}) {
    ActionMap map;
    map.gait.enabled = gait_on;
    map.action_clip = 3.0;  // some actions lie beyond it
    map.dt = 0.02;
    const int H = 5, n = 3;
    LowLevelController ctl(n, map, nullptr, nullptr, H);
    ASSERT_EQ(ctl.history(), H);
    Rng rng(11, gait_on);
    std::vector<OldHistory> old(n, OldHistory(H));
    std::vector<double> phase(n);
    std::vector<float> o(P), got(kNumJoints), want(kNumJoints), obs_got(student_obs_size(H)), obs_want(student_obs_size(H));
    int checked = 0;
    for (int t = 0; t < 400; ++t) {
      for (int i = 0; i < n; ++i) {
        for (float& v : o) v = static_cast<float>(rng.uniform(-2, 2));
        if (t % 97 == i * 13 || t == 0) {  // an episode (re)starts
          phase[i] = rng.uniform(0.0, 2 * kPi);
          ctl.reset(i, phase[i], o.data());
          old[i].record(o.data(), true);
        } else {
          ctl.record(i, o.data());
          old[i].record(o.data(), false);
        }
        const std::array<double, kNumCommands> cmd{rng.uniform(-1.5, 1.5), rng.uniform(-1, 1), rng.uniform(-1.5, 1.5),
                                                   rng.uniform(0.1, 0.4), rng.uniform(-1, 1)};
        std::array<float, kNumJoints> a{};
        for (float& v : a) v = static_cast<float>(rng.uniform(-5, 5));
        ctl.student_obs(i, cmd, obs_got.data());
        old[i].obs(cmd, obs_want.data());
        ASSERT_EQ(std::memcmp(obs_got.data(), obs_want.data(), sizeof(float) * obs_got.size()), 0) << "step " << t;
        ctl.map_action(i, cmd, a.data(), got.data());
        old_action_path(map.gait, map.action_clip, map.target_margin, map.dt, &phase[i], cmd, a.data(), want.data());
        ASSERT_EQ(std::memcmp(got.data(), want.data(), sizeof(float) * kNumJoints), 0) << "step " << t << " robot " << i;
        ASSERT_EQ(ctl.phase(i), phase[i]);
        ++checked;
      }
    }
    EXPECT_EQ(checked, 1200);
  }
}

// the deployed step with the shipped student: the policy's own output on the observation built
// by hand, mapped; x̂_m is the motion estimator's output on the newest frames
TEST(LowLevelController, ActRunsTheShippedStudentAndItsMotionEstimator) {
  const auto dir = lowlevel_dir();
  LowLevelController ctl = LowLevelController::load(2, (dir / "student.safetensors").string(),
                                                    (dir / "motion_estimator.safetensors").string());
  ASSERT_GT(ctl.history(), 0);
  EXPECT_EQ(ctl.action_map().gait.enabled, ctl.policy()->metadata("gait", "{}") != "{}");
  const int H = ctl.history();
  const PolicyFile& student = *ctl.policy();
  const PolicyFile& motion = *ctl.motion();
  Rng rng(5);
  std::vector<float> o(P), o2(P), offsets(kNumJoints);
  for (float& v : o) v = static_cast<float>(rng.uniform(-0.5, 0.5));
  for (float& v : o2) v = static_cast<float>(rng.uniform(-0.5, 0.5));
  const std::array<double, kNumCommands> cmd{0.4, 0, 0.1, 0.27, 0.05};
  ctl.reset(1, 1.0, o.data());
  ctl.act(1, o2.data(), cmd, offsets.data());
  // by hand: o2 newest, then H - 1 copies of o, then the command
  std::vector<float> obs(student_obs_size(H));
  std::copy(o2.begin(), o2.end(), obs.begin());
  for (int a = 1; a < H; ++a) std::copy(o.begin(), o.end(), obs.begin() + a * P);
  for (int c = 0; c < kNumCommands; ++c) obs[H * P + c] = static_cast<float>(cmd[c]);
  const std::vector<float> a = student.act(obs);
  LowLevelController mapper(1, ctl.action_map(), nullptr, nullptr, H);
  mapper.reset(0, 1.0, o.data());
  std::vector<float> want(kNumJoints);
  mapper.map_action(0, cmd, a.data(), want.data());
  for (int j = 0; j < kNumJoints; ++j) EXPECT_EQ(offsets[j], want[j]) << "joint " << j;
  const std::vector<float> m = motion.act(std::vector<float>(obs.begin(), obs.begin() + motion.obs_dim()));
  for (int k = 0; k < 5; ++k) EXPECT_EQ(ctl.motion_estimate(1)[k], m[k]);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(ctl.motion_estimate(0)[k], 0.0f);  // robot 0 never acted
}

// issue #46: a batch of robots through the student at once gives what act() gives robot by robot,
// up to the matrix product's float rounding, the history and stride phase advanced alike
TEST(LowLevelController, ABatchActsAsEachRobotAlone) {
  const auto dir = lowlevel_dir();
  const int n = 5;
  auto load = [&] {
    return LowLevelController::load(n, (dir / "student.safetensors").string(), (dir / "motion_estimator.safetensors").string());
  };
  LowLevelController one = load(), many = load();
  Rng rng(9);
  std::vector<float> o(static_cast<size_t>(n) * P);
  for (float& v : o) v = static_cast<float>(rng.uniform(-0.5, 0.5));
  std::vector<LowLevelController::Slot> slots;
  for (int i = 0; i < n; ++i) {
    one.reset(i, 0.3 * i, o.data() + i * P), many.reset(i, 0.3 * i, o.data() + i * P);
    slots.push_back({&many, n - 1 - i});  // the batch in another order than the ids
  }
  std::vector<Command> cmds(n);
  std::vector<float> got(static_cast<size_t>(n) * kNumJoints), want(kNumJoints), o_batch(o.size());
  double worst = 0;
  for (int t = 0; t < 3; ++t) {
    for (float& v : o) v = static_cast<float>(rng.uniform(-0.5, 0.5));
    for (int j = 0; j < n; ++j) {
      const int id = slots[j].id;
      cmds[j] = {rng.uniform(-1, 1), 0.0, rng.uniform(-1, 1), rng.uniform(0.15, 0.35), rng.uniform(-0.5, 0.5)};
      std::copy_n(o.begin() + id * P, P, o_batch.begin() + j * P);
    }
    LowLevelController::act_batch(slots, o_batch.data(), cmds.data(), got.data());
    for (int j = 0; j < n; ++j) {
      const int id = slots[j].id;
      one.act(id, o.data() + id * P, cmds[j], want.data());
      for (int k = 0; k < kNumJoints; ++k) worst = std::max(worst, std::abs(static_cast<double>(got[j * kNumJoints + k] - want[k])));
      for (int k = 0; k < 5; ++k) EXPECT_NEAR(many.motion_estimate(id)[k], one.motion_estimate(id)[k], 1e-4);
      EXPECT_EQ(many.phase(id), one.phase(id));
    }
  }
  EXPECT_LT(worst, 1e-4);  // offsets in action units (0.25 rad each)
  // a batch over two students is refused: it would run one of them for both
  LowLevelController other = load();
  other.reset(0, 0.0, o.data());
  EXPECT_THROW(LowLevelController::act_batch({{&many, 0}, {&other, 0}}, o.data(), cmds.data(), got.data()), Error);
}

TEST(LowLevelController, RefusesFilesOfTheWrongKind) {
  const auto dir = lowlevel_dir();
  // the teacher reads the privileged state, not a history: not a student
  try {
    LowLevelController::load(1, (dir / "teacher.safetensors").string());
    FAIL() << "the teacher was taken for a student";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("teacher.safetensors: not a low-level student"), std::string::npos) << e.what();
  }
  // the student's file in the motion estimator's place
  try {
    LowLevelController::load(1, (dir / "student.safetensors").string(), (dir / "student.safetensors").string());
    FAIL() << "the student was taken for a motion estimator";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("not a motion estimator"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LowLevelController::load(1, (dir / "missing.safetensors").string()), UsageError);
  ActionMap map;
  LowLevelController no_policy(1, map);
  std::vector<float> o(P), off(kNumJoints);
  EXPECT_THROW(no_policy.act(0, o.data(), {0, 0, 0, 0.3, 0}, off.data()), Error);
}

}  // namespace
}  // namespace hipan
