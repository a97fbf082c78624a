#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <iostream>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/core/rng.h"
#include "hipan/rl/blas_check.h"
#include "hipan/rl/gae.h"
#include "hipan/rl/modules.h"
#include "hipan/rl/policy_file.h"
#include "hipan/rl/ppo.h"
#include "hipan/rl/safetensors.h"
#include "hipan/rl/student.h"
#include "hipan/rl/trainer.h"
#include "hipan/tasks/classic.h"
#include "hipan/tasks/locomotion.h"
#include "hipan/tasks/navigation.h"
#include "hipan/world/family.h"
#include "hipan/tasks/registry.h"
#include "hipan/nav/hipan_teacher.h"
#include "hipan/robot/obs_layout.h"
#include "../test_worlds.h"
#include "../test_dirs.h"

namespace hipan {

namespace fs = std::filesystem;

TEST(Gae, MatchesAHandComputedReferenceWithTimeouts) {
  // two envs, three steps; env 0 terminates at t = 1, env 1 times out at t = 0
  const double g = 0.9, l = 0.8;
  auto rewards = torch::tensor({{1.0, 2.0}, {0.5, 1.0}, {2.0, 0.0}});
  const auto values = torch::tensor({{0.3, 0.4}, {0.2, 0.6}, {0.1, 0.5}});
  const auto dones = torch::tensor({{0.0, 1.0}, {1.0, 0.0}, {0.0, 0.0}});
  const auto truncated = torch::tensor({{0.0, 1.0}, {0.0, 0.0}, {0.0, 0.0}});
  const auto final_values = torch::tensor({{0.0, 0.7}, {0.0, 0.0}, {0.0, 0.0}});
  rewards = bootstrap_truncated(rewards, truncated, final_values, g);
  EXPECT_NEAR(rewards[0][1].item<double>(), 2.0 + 0.9 * 0.7, 1e-6);
  const auto last = torch::tensor({0.25, 0.35});
  const auto adv = compute_gae(rewards, values, dones, last, g, l);
  // env 0: t2: d = 2 + .9*.25 - .1 = 2.125; t1 (terminal): d = .5 - .2 = .3; t0: d = 1 + .9*.2 - .3 = .88,
  //        A0 = .88 + .72 * .3 = 1.096
  EXPECT_NEAR(adv[2][0].item<double>(), 2.125, 1e-6);
  EXPECT_NEAR(adv[1][0].item<double>(), 0.3, 1e-6);
  EXPECT_NEAR(adv[0][0].item<double>(), 1.096, 1e-6);
  // env 1: t2: d = 0 + .9*.35 - .5 = -.185; t1: d = 1 + .9*.5 - .6 = .85, A1 = .85 + .72*(-.185) = .7168;
  //        t0 (timed out, bootstrapped): d = 2.63 - .4 = 2.23, no recursion past the boundary
  EXPECT_NEAR(adv[2][1].item<double>(), -0.185, 1e-6);
  EXPECT_NEAR(adv[1][1].item<double>(), 0.7168, 1e-6);
  EXPECT_NEAR(adv[0][1].item<double>(), 2.23, 1e-6);
}

TEST(Ppo, LossTermsAgainstReferenceValues) {
  const auto ratio = torch::tensor({0.5, 1.0, 1.5}), adv = torch::tensor({1.0, -2.0, 3.0});
  // terms: max(-.5, -.8) = -.5; max(2, 2) = 2; max(-4.5, -3.6) = -3.6 -> mean -0.7
  EXPECT_NEAR(surrogate_loss(ratio, adv, 0.2).item<double>(), -0.7, 1e-6);
  const auto v = torch::tensor({1.0, 2.0}), v_old = torch::tensor({0.5, 2.1}), ret = torch::tensor({1.5, 1.0});
  // clipped: v_c = (.7, 2.0); max((1-1.5)^2, (.7-1.5)^2) = .64; max(1, 1) = 1 -> .82
  EXPECT_NEAR(value_loss(v, v_old, ret, 0.2, true).item<double>(), 0.82, 1e-6);
  EXPECT_NEAR(value_loss(v, v_old, ret, 0.2, false).item<double>(), 0.625, 1e-6);
  // kl of identical gaussians is 0; of shifted means (d^2 / 2 s^2)
  const auto m0 = torch::zeros({4, 2}), s = torch::ones({2});
  EXPECT_NEAR(gaussian_kl(m0, s, m0, s).item<double>(), 0.0, 1e-9);
  EXPECT_NEAR(gaussian_kl(m0, s, m0 + 0.5, s).item<double>(), 0.25, 1e-6);
  EXPECT_DOUBLE_EQ(adapt_learning_rate(1e-3, 0.05, 0.01), 1e-3 / 1.5);
  EXPECT_DOUBLE_EQ(adapt_learning_rate(1e-3, 0.001, 0.01), 1.5e-3);
  EXPECT_DOUBLE_EQ(adapt_learning_rate(1e-3, 0.01, 0.01), 1e-3);
  EXPECT_DOUBLE_EQ(adapt_learning_rate(1e-5, 1.0, 0.01), 1e-5);
  // log-density of a standard normal at 0, two dims
  EXPECT_NEAR(gaussian_log_prob(torch::zeros({1, 2}), torch::zeros({1, 2}), torch::ones({2})).item<double>(),
              -std::log(2 * M_PI), 1e-6);
}

TEST(Normalizer, RunningStatisticsEqualTheWholeBatchs) {
  torch::manual_seed(0);
  const auto x = torch::randn({1000, 3}) * torch::tensor({1.0, 2.0, 0.5}) + torch::tensor({3.0, -1.0, 0.0});
  Normalizer n(3);
  for (int k = 0; k < 10; ++k) n->update(x.slice(0, 100 * k, 100 * (k + 1)));
  EXPECT_TRUE(torch::allclose(n->mean, x.mean(0), 1e-4, 1e-4));
  EXPECT_TRUE(torch::allclose(n->var, x.var(0, false), 1e-3, 1e-3));
  EXPECT_EQ(n->count.item<double>(), 1000);
}

TEST(Normalizer, IdentityDimsGiveTheValuesOfTheWholeComputationWithTheirStatisticsReset) {
  // keep_identity (ppo.unnormalized_slices): update skips those dims and forward divides them by
  // 1 + eps: what updating every dim and then resetting those to mean 0, var 1 gave, bit for bit in
  // those dims and up to the reductions' rounding (a narrower batch sums in another order) in the rest
  torch::manual_seed(1);
  const auto dims = torch::tensor({0, 2, 3, 6}, torch::kInt64);
  Normalizer whole(7), part(7);
  part->keep_identity(dims);
  EXPECT_TRUE(torch::equal(part->normalized, torch::tensor({1, 4, 5}, torch::kInt64)));
  for (int k = 0; k < 5; ++k) {
    const auto x = torch::randn({64, 7}) * 3.0 + 1.5;
    whole->update(x);
    whole->mean.index_fill_(0, dims, 0.0), whole->var.index_fill_(0, dims, 1.0);
    part->update(x);
    EXPECT_TRUE(torch::allclose(part->mean, whole->mean, 1e-6, 1e-6)) << k;
    EXPECT_TRUE(torch::allclose(part->var, whole->var, 1e-6, 1e-6)) << k;
    const auto yp = part->forward(x), yw = whole->forward(x);
    EXPECT_TRUE(torch::equal(yp.index_select(1, dims), yw.index_select(1, dims))) << k;
    EXPECT_TRUE(torch::equal(yp.index_select(1, dims), x.index_select(1, dims) / (1.0f + 1e-2f))) << k;
    EXPECT_TRUE(torch::allclose(yp, yw, 1e-5, 1e-5)) << k;
  }
  EXPECT_EQ(part->mean[0].item<float>(), 0.0f);
  EXPECT_EQ(part->var[0].item<float>(), 1.0f);
  EXPECT_NE(part->mean[1].item<float>(), 0.0f);
  part->keep_identity(torch::zeros({0}, torch::kInt64));  // none: every dim normalised again
  EXPECT_FALSE(part->normalized.defined());
}

TEST(Safetensors, RoundTripAndHeaderConformance) {
  SafetensorsFile f;
  f.tensors.push_back({"b.weight", {2, 3}, {1, 2, 3, 4, 5, 6}});
  f.tensors.push_back({"a.bias", {2}, {7, 8}});
  f.metadata["note"] = "x";
  const std::string bytes = safetensors_bytes(f);
  uint64_t n = 0;
  for (int i = 0; i < 8; ++i) n |= static_cast<uint64_t>(static_cast<unsigned char>(bytes[i])) << (8 * i);
  EXPECT_EQ((8 + n) % 8, 0u);
  EXPECT_EQ(bytes.size(), 8 + n + 8 * sizeof(float));
  const auto header = nlohmann::json::parse(bytes.substr(8, n));
  EXPECT_EQ(header["b.weight"]["dtype"], "F32");
  EXPECT_EQ(header["b.weight"]["data_offsets"][1], 24);
  EXPECT_EQ(header["__metadata__"]["note"], "x");
  const SafetensorsFile r = parse_safetensors(bytes, "mem");
  ASSERT_EQ(r.tensors.size(), 2u);
  EXPECT_EQ(r.at("b.weight").data, f.tensors[0].data);
  EXPECT_EQ(r.at("a.bias").shape, std::vector<int64_t>{2});
  EXPECT_EQ(r.metadata.at("note"), "x");
  // truncated and corrupted files are refused
  EXPECT_THROW(parse_safetensors(bytes.substr(0, bytes.size() - 4), "mem"), Error);
  EXPECT_THROW(parse_safetensors(bytes.substr(0, 5), "mem"), Error);
  std::string bad = bytes;
  bad[9] = '#';
  EXPECT_THROW(parse_safetensors(bad, "mem"), Error);
}

namespace {

TrainConfig small_config(const std::string& task, int iterations) {
  TrainConfig c;
  c.task = task;
  c.num_envs = 8;
  c.iterations = iterations;
  c.seed = 3;
  c.save_interval = 1000;
  c.ppo.network.actor_hidden = {32, 32};
  c.ppo.network.critic_hidden = {32, 32};
  c.source_yaml = "task: " + task + "\n";
  return c;
}

// the observation as the exported file normalises it, as a 1 x D batch for libtorch
torch::Tensor normalised_input(const PolicyFile& p, const std::vector<float>& obs) {
  const auto& sf = p.file();
  const auto mean = torch::tensor(sf.at("obs_norm.mean").data), var = torch::tensor(sf.at("obs_norm.var").data);
  return ((torch::tensor(obs) - mean) / (var.sqrt() + 1e-2)).unsqueeze(0);
}

std::vector<torch::Tensor> parameters_of(PpoTrainer& t) {
  std::vector<torch::Tensor> p;
  for (const auto& x : t.policy()->parameters()) p.push_back(x.detach().clone());
  return p;
}

}  // namespace

TEST(Trainer, ResumeContinuesBitForBit) {
  const testing::TempDir dir("rl_resume");
  const fs::path a = dir / "a", b = dir / "b";
  ClassicConfig ec;
  ec.num_envs = 8;
  ec.seed = 3;
  // 2N iterations in one go
  auto env_a = make_cartpole(ec);
  PpoTrainer ta(*env_a, small_config("cartpole", 6), a);
  ta.train(false);
  // N, then a fresh process-like start that resumes, then N more
  {
    auto env = make_cartpole(ec);
    PpoTrainer t(*env, small_config("cartpole", 3), b);
    t.train(false);
  }
  auto env_b = make_cartpole(ec);
  PpoTrainer tb(*env_b, small_config("cartpole", 6), b);
  tb.resume();
  EXPECT_EQ(tb.iteration(), 3);
  tb.train(false);
  const auto pa = parameters_of(ta), pb = parameters_of(tb);
  ASSERT_EQ(pa.size(), pb.size());
  for (size_t i = 0; i < pa.size(); ++i) EXPECT_TRUE(torch::equal(pa[i], pb[i])) << "parameter " << i;
  EXPECT_EQ(ta.last().mean_return, tb.last().mean_return);
  // the metrics file has one row per iteration, the resumed run's too
  const std::string csv = read_file(b / "metrics.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7);
  // a corrupted checkpoint is refused with a clear error
  write_file_atomic(b / "checkpoint.pt", "not a checkpoint");
  try {
    tb.resume();
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint"), std::string::npos);
  }
}

namespace {

// a mirror-symmetric toy task: two coordinates (x, y) to drive to zero, the mirror y -> -y with the
// action's second channel negated
class MirrorTask : public VecEnv {
 public:
  // bias: the goal's y; a task whose declared mirror (y -> -y) is not its true symmetry when bias != 0
  explicit MirrorTask(int n, float bias = 0.0f)
      : x_(2 * n), layout_(ObsLayout::sequential("mirror", {{"xy", 2}})), rng_(5), bias_(bias) {
    reset_all();
  }
  int num_envs() const override { return static_cast<int>(x_.size() / 2); }
  int action_dim() const override { return 2; }
  const ObsLayout& obs_layout() const override { return layout_; }
  void reset(const std::vector<int>& ids) override {
    for (int i : ids) x_[2 * i] = rng_.uniform(-1, 1), x_[2 * i + 1] = rng_.uniform(-1, 1);
  }
  void observe(float* obs, float* critic) const override {
    std::copy(x_.begin(), x_.end(), obs);
    if (critic != nullptr && critic != obs) std::copy(x_.begin(), x_.end(), critic);
  }
  void step(const float* a, StepResult& out) override {
    const int n = num_envs();
    out.rewards.assign(n, 0), out.terminated.assign(n, 0), out.truncated.assign(n, 0);
    out.final_critic_obs.assign(2 * n, 0);
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < 2; ++k) x_[2 * i + k] = std::clamp(x_[2 * i + k] + 0.1f * std::clamp(a[2 * i + k], -1.0f, 1.0f), -2.0f, 2.0f);
      out.rewards[i] = -(x_[2 * i] * x_[2 * i] + (x_[2 * i + 1] - bias_) * (x_[2 * i + 1] - bias_));
    }
    if (++t_ % 20 == 0) {
      for (int i = 0; i < n; ++i) out.truncated[i] = 1;
      std::copy(x_.begin(), x_.end(), out.final_critic_obs.begin());
      reset_all();
    }
  }
  std::string save_state() const override { return ""; }
  void load_state(const std::string&) override {}
  Symmetry symmetry() const override {
    SignedPermutation m = SignedPermutation::identity(2);
    m.sign[1] = -1;
    return {m, m, m};
  }

 private:
  void reset_all() {
    std::vector<int> all(num_envs());
    for (int i = 0; i < num_envs(); ++i) all[i] = i;
    reset(all);
  }
  std::vector<float> x_;
  ObsLayout layout_;
  Rng rng_;
  float bias_{0};
  int t_{0};
};

// mean |mu(M s) - M mu(s)| over a grid of states, the policy's asymmetry
double asymmetry(const PolicyFile& p) {
  double sum = 0;
  int n = 0;
  for (float x = -1; x <= 1.01f; x += 0.25f) {
    for (float y = 0.25f; y <= 1.01f; y += 0.25f) {
      const auto a = p.act({x, y}), b = p.act({x, -y});
      sum += std::abs(b[0] - a[0]) + std::abs(b[1] + a[1]), ++n;
    }
  }
  return sum / n;
}

// the mirror task's training config: small, 20 steps per roll-out
TrainConfig mirror_config(int iterations, double init_std) {
  TrainConfig c = small_config("mirror", iterations);
  c.ppo.steps_per_env = 20;
  c.ppo.network.init_std = init_std;
  return c;
}

}  // namespace

// issue #19: with rsl_rl's old log-probability (the original sample's) on the mirrored samples, a
// policy that is not symmetric sees mirrored actions far from its mean, and the unclipped positive
// advantages among them widen the action std; the roll-out policy's log pi_old(M a | M s) does not
TEST(Trainer, MirroredOldLogProbabilitiesKeepTheActionStdFromWidening) {
  const testing::TempDir dir("rl_symmetry_std");
  auto final_std = [&](bool mirrored, const std::string& name) {
    MirrorTask env(32, 1.5f);  // the true optimum is not mirror-symmetric: the policy cannot become so
    TrainConfig c = mirror_config(60, 0.2);
    c.ppo.symmetry_augmentation = true;
    c.ppo.mirrored_old_log_prob = mirrored;
    PpoTrainer t(env, c, dir / name);
    t.train(false);
    return std::pair{t.last().action_std, t.last().extras.at("mirror_outside_clip")};
  };
  const auto [original, original_ratio] = final_std(false, "original");
  const auto [mirrored, mirrored_ratio] = final_std(true, "mirrored");
  std::cout << "[ result ] after 60 iterations: action std (from 0.2) original old log-prob " << original
            << ", mirrored " << mirrored << "; the mirrored samples outside the clip range at the update's start "
            << original_ratio << ", "
            << mirrored_ratio << "\n";
  // the mechanism: before the update's first step a mirrored sample's ratio is 1 with its own old
  // log-probability, and outside the clip range for many with the original's (measured 2026-12-18 on
  // four OpenBLAS kernels: 0.12-0.70 of them, in the last iteration's first minibatch)
  EXPECT_EQ(mirrored_ratio, 0.0);
  EXPECT_GT(original_ratio, 0.05);
  // and its effect, with margin for other CPUs' floats: the std widens less (0.204 against 0.218-0.239)
  EXPECT_LT(mirrored, original);
  const PpoConfig read = PpoConfig::from_config(ConfigReader::parse("symmetry:\n  old_log_prob: mirrored\n", "p.yaml"));
  EXPECT_TRUE(read.mirrored_old_log_prob);
  EXPECT_THROW(PpoConfig::from_config(ConfigReader::parse("symmetry:\n  old_log_prob: other\n", "p.yaml")), Error);
}

// issue #19: a minibatch whose loss is not finite is skipped, never applied; an update with no
// finite minibatch stops the run with an error (v8h's nan spread into every weight, and the run died
// later on a nan action)
TEST(Trainer, ANonFiniteLossIsNeverAppliedAndStopsTheRun) {
  const testing::TempDir dir("rl_nonfinite");
  MirrorTask env(8, std::numeric_limits<float>::quiet_NaN());  // every reward nan
  TrainConfig c = small_config("mirror", 3);
  PpoTrainer t(env, c, dir);
  try {
    t.train(false);
    ADD_FAILURE() << "a run whose every loss is nan trained on";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
  }
}

// issue #19: the action std's ceiling; issue #45: as a projection, so that a std at the ceiling
// can still narrow (v8h-v8k's clamp alone passed no gradient above it and the std froze at 1.0)
TEST(Trainer, TheActionStdStaysUnderItsCeilingAndCanNarrowFromIt) {
  ActorCriticConfig c;
  c.init_std = 1.0;
  c.max_std = 1.0;
  ActorCritic ac(3, 3, 2, c);
  {
    torch::NoGradGuard guard;
    ac->log_std.fill_(std::log(5.0));  // as v8f's rear calves had it
  }
  EXPECT_NEAR(ac->action_std()[0].item<double>(), 1.0, 1e-6);
  ac->project_std();  // what the trainer does after every optimizer step
  EXPECT_NEAR(ac->log_std[0].item<double>(), 0.0, 1e-7);
  // at the ceiling a loss that wants a narrower std reaches the parameter: descent lowers it
  ac->action_std().sum().backward();
  EXPECT_GT(ac->log_std.grad()[0].item<double>(), 0.5);
  torch::optim::SGD sgd(std::vector<torch::Tensor>{ac->log_std}, torch::optim::SGDOptions(0.1));
  sgd.step();
  ac->project_std();
  EXPECT_LT(ac->action_std()[0].item<double>(), 0.95);
  // and one that wants it wider is stopped at the ceiling by the projection
  sgd.zero_grad();
  (-20.0 * ac->action_std().sum()).backward();
  sgd.step();
  ac->project_std();
  EXPECT_NEAR(ac->action_std()[1].item<double>(), 1.0, 1e-6);
  EXPECT_LE(ac->log_std.max().item<double>(), 1e-7);
  // the trainer projects after each step: an entropy bonus that would widen every std leaves the
  // parameter at the ceiling, not above it (where the clamp would freeze it)
  {
    const testing::TempDir dir("rl_std_ceiling");
    MirrorTask env(16, 0.0f);
    TrainConfig t = mirror_config(4, 1.0);
    t.ppo.network.max_std = 1.0;
    t.ppo.entropy_coef = 5.0;
    PpoTrainer trainer(env, t, dir.path());
    trainer.train(false);
    EXPECT_LE(trainer.policy()->log_std.max().item<double>(), 1e-7);
    EXPECT_NEAR(trainer.last().extras.at("action_std_max"), 1.0, 1e-6);
  }
  // below it the std is the parameter's
  ActorCriticConfig free = c;
  free.max_std = 0.0;
  ActorCritic open(3, 3, 2, free);
  EXPECT_NEAR(open->action_std()[1].item<double>(), 1.0, 1e-6);
  EXPECT_THROW(PpoConfig::from_config(ConfigReader::parse("network:\n  init_std: 1.0\n  max_std: 0.5\n", "p.yaml")), Error);
  EXPECT_EQ(PpoConfig::from_config(ConfigReader::parse("network:\n  max_std: 1.5\n", "p.yaml")).network.max_std, 1.5);
}

// rsl_rl's symmetry: the augmented update (and the mirror loss) make the policy mirror-symmetric;
// a task without a mirror is refused
TEST(Trainer, SymmetryAugmentationMakesThePolicyMirrorSymmetric) {
  const testing::TempDir dir("rl_symmetry");
  auto run = [&](bool augment, double mirror_loss, const std::string& name) {
    MirrorTask env(32);
    TrainConfig c = mirror_config(15, 0.5);
    c.ppo.symmetry_augmentation = augment;
    c.ppo.mirror_loss_coef = mirror_loss;
    PpoTrainer t(env, c, dir / name);
    t.train(false);
    return asymmetry(PolicyFile::load(dir / name / "policy.safetensors"));
  };
  const double plain = run(false, 0, "plain"), augmented = run(true, 0, "augmented"), both = run(true, 1.0, "both");
  std::cout << "[ result ] asymmetry: plain " << plain << ", augmented " << augmented << ", with the mirror loss " << both
            << "\n";
  EXPECT_LT(augmented, 0.6 * plain);
  EXPECT_LT(both, 0.6 * plain);
  ClassicConfig ec;
  ec.num_envs = 4;
  auto cartpole = make_cartpole(ec);
  TrainConfig c = small_config("cartpole", 1);
  c.ppo.symmetry_augmentation = true;
  EXPECT_THROW(PpoTrainer(*cartpole, c, dir / "refused"), Error);
}

TEST(Trainer, ExportedPolicyRunsWithoutTorchAndChecksItsLayout) {
  const testing::TempDir dir("rl_export");
  ClassicConfig ec;
  ec.num_envs = 8;
  auto env = make_cartpole(ec);
  PpoTrainer t(*env, small_config("cartpole", 2), dir);
  t.train(false);
  const PolicyFile p = PolicyFile::load(dir / "policy.safetensors");
  EXPECT_EQ(p.obs_dim(), 4);
  EXPECT_EQ(p.action_dim(), 1);
  p.require_layout(env->obs_layout());
  EXPECT_THROW(p.require_layout(make_cartpole({8, 0, true})->obs_layout()), Error);
  // the torch-free forward pass equals libtorch's on the normalised observation
  const std::vector<float> obs = {0.1f, -0.2f, 0.03f, 0.4f};
  const auto mine = p.act(obs);
  const auto& sf = p.file();
  const auto ref = t.policy()->action_mean(normalised_input(p, obs));
  EXPECT_NEAR(mine[0], ref[0][0].item<float>(), 1e-4);
  EXPECT_THROW(p.act({1.0f, NAN, 0.0f, 0.0f}), Error);
  EXPECT_THROW(p.act({1.0f}), Error);
  // a tensor of the wrong shape is refused
  SafetensorsFile broken = sf;
  broken.tensors[0].shape = {4, 32};  // transposed: the values fit, the layer does not
  save_safetensors(broken, dir / "broken.safetensors");
  EXPECT_THROW(PolicyFile::load(dir / "broken.safetensors"), Error);
}

namespace {
// the teacher's form on cart-pole (paper Fig. 3): an encoder over theta and theta_dot, a backbone
// over the rest and z (3)
TrainConfig encoded_cartpole_config(int iterations) {
  TrainConfig c = small_config("cartpole", iterations);
  c.ppo.network.encoder_slices = {"theta", "theta_dot"};
  c.ppo.network.encoder_hidden = {16};
  c.ppo.network.latent = 3;
  return c;
}
}  // namespace

TEST(Trainer, AFineTuneStartsAsItsPolicyAndWarmsItsCriticAlone) {
  // ppo.init_policy (issue #19, v8j): the actor, encoder, log-std and normaliser from an exported
  // file; during ppo.critic_warmup only the critic learns
  const testing::TempDir dir("rl_init_policy");
  ClassicConfig ec;
  ec.num_envs = 8;
  auto env = make_cartpole(ec);
  const TrainConfig c = encoded_cartpole_config(3);
  {
    PpoTrainer first(*env, c, dir / "first");
    first.train(false);
  }
  const fs::path init = dir / "first" / "policy.safetensors";
  const PolicyFile before = PolicyFile::load(init);
  TrainConfig f = c;
  f.seed = 11;  // another initialisation: only the file can make the actors agree
  f.iterations = 2;
  f.ppo.init_policy = init.string();
  f.ppo.critic_warmup = 2;
  PpoTrainer tuned(*env, f, dir / "tuned");
  for (const std::vector<float>& obs : {std::vector<float>{0.1f, -0.2f, 0.03f, 0.4f}, {-1.0f, 0.5f, -0.1f, 2.0f}}) {
    const auto mine = tuned.act_deterministic(torch::tensor(obs).unsqueeze(0));
    EXPECT_NEAR(mine[0][0].item<float>(), before.act(obs)[0], 1e-4);  // it starts as the file's policy
  }
  const torch::Tensor critic0 = tuned.policy()->critic->layers->parameters()[0].clone();
  tuned.train(false);
  const PolicyFile after = PolicyFile::load(dir / "tuned" / "policy.safetensors");
  // the actor did not move (the normaliser did: it goes on counting)
  for (const std::string name : {"actor.0.weight", "actor.2.bias", "encoder.0.weight", "encoder.1.bias"}) {
    EXPECT_EQ(after.file().at(name).data, before.file().at(name).data) << name;
  }
  EXPECT_EQ(after.file().at("actor.log_std").data, before.file().at("actor.log_std").data);
  EXPECT_GT((tuned.policy()->critic->layers->parameters()[0] - critic0).abs().max().item<double>(), 0.0);
  // after the warm-up the actor learns again
  f.iterations = 4;
  f.ppo.critic_warmup = 1;
  PpoTrainer moving(*env, f, dir / "moving");
  moving.train(false);
  const PolicyFile moved = PolicyFile::load(dir / "moving" / "policy.safetensors");
  EXPECT_NE(moved.file().at("actor.0.weight").data, before.file().at("actor.0.weight").data);
  // refused: a missing file, another task's layout, an encoder the file lacks
  f.ppo.init_policy = (dir / "missing.safetensors").string();
  EXPECT_THROW(PpoTrainer(*env, f, dir / "x"), UsageError);
  f.ppo.init_policy = init.string();
  auto other = make_cartpole({8, 0, true});
  EXPECT_THROW(PpoTrainer(*other, f, dir / "y"), Error);
  f.ppo.network.encoder_slices.clear();
  EXPECT_THROW(PpoTrainer(*env, f, dir / "z"), Error);
}

TEST(Trainer, AnEncodedPolicyExportsAndRunsWithoutTorch) {
  // the teacher's form (paper Fig. 3): an encoder over some slices, a backbone over the rest and z
  const testing::TempDir dir("rl_export_encoder");
  ClassicConfig ec;
  ec.num_envs = 8;
  auto env = make_cartpole(ec);
  TrainConfig c = encoded_cartpole_config(2);
  PpoTrainer t(*env, c, dir);
  ASSERT_TRUE(t.policy()->has_encoder());
  EXPECT_EQ(t.policy()->encoded.offset, 2);
  EXPECT_EQ(t.policy()->encoded.size, 2);
  t.train(false);
  const PolicyFile p = PolicyFile::load(dir / "policy.safetensors");
  ASSERT_TRUE(p.has_encoder());
  EXPECT_EQ(p.latent_dim(), 3);
  const std::vector<float> obs = {0.1f, -0.2f, 0.03f, 0.4f};
  const torch::Tensor x = normalised_input(p, obs);
  EXPECT_NEAR(p.act(obs)[0], t.policy()->action_mean(x)[0][0].item<float>(), 1e-4);
  const std::vector<float> z = p.latent(obs);
  const torch::Tensor zref = t.policy()->latent(x);
  ASSERT_EQ(z.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(z[k], zref[0][k].item<float>(), 1e-4);
  // slices that are not contiguous are refused
  c.ppo.network.encoder_slices = {"x", "theta"};
  EXPECT_THROW(PpoTrainer(*env, c, dir), Error);
}

// a small high-level teacher (the shipped config's network) on an open 8 x 8 m world
struct SmallTeacher {
  std::unique_ptr<NavigationEnv> env;
  TrainConfig config;
};
SmallTeacher small_teacher() {
  NavigationConfig nc;
  nc.worlds = {testing::open_world()};
  nc.bands = {{2, 5}};
  nc.problems_per_band = 10;
  SmallTeacher t;
  t.env = std::make_unique<NavigationEnv>(nc, 4, 1);
  const ConfigReader reader = ConfigReader::load(config_dir() / "train" / "navigation-teacher.yaml");
  t.config = TrainConfig::from_config(reader);
  t.config.num_envs = 4;
  t.config.iterations = 2;
  t.config.ppo.steps_per_env = 8;
  t.config.ppo.minibatches = 2;
  return t;
}

TEST(Trainer, ASpatialPolicyExportsAndRunsWithoutTorch) {
  // the high-level teacher's form (paper Fig. 3): convolutions over M_3D and M_2.5D to z_s
  const testing::TempDir dir("rl_export_spatial");
  SmallTeacher st = small_teacher();
  PpoTrainer t(*st.env, st.config, dir);
  ASSERT_TRUE(t.policy()->has_spatial());
  t.train(false);
  const PolicyFile p = PolicyFile::load(dir / "policy.safetensors");
  p.require_layout(navigation_teacher_layout());
  ASSERT_TRUE(p.has_encoder());
  EXPECT_EQ(p.latent_dim(), 32);
  // an observation with structure in the maps: a random occupancy and elevation
  const int d = navigation_teacher_layout().size();
  std::vector<float> obs(d), crit(d);
  std::vector<float> all(4 * d), all_crit(4 * d);
  st.env->observe(all.data(), all_crit.data());
  Rng rng(4, 5);
  for (int k = 0; k < d; ++k) obs[k] = all[k] + static_cast<float>(k < 1694 ? rng.bernoulli(0.3) : rng.uniform(-0.2, 0.2));
  const torch::Tensor x = normalised_input(p, obs);
  const auto ref = t.policy()->action_mean(x);
  const auto mine = p.act(obs);
  ASSERT_EQ(mine.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(mine[k], ref[0][k].item<float>(), 2e-4) << "channel " << k;
  const std::vector<float> z = p.latent(obs);
  const torch::Tensor zref = t.policy()->latent(x);
  for (int k = 0; k < 32; ++k) EXPECT_NEAR(z[k], zref[0][k].item<float>(), 2e-4) << "z " << k;
  // act with the latent from one pass gives the same action and latent as the two calls
  std::vector<float> z1;
  const auto a1 = p.act(obs, &z1);
  EXPECT_EQ(a1, mine);
  EXPECT_EQ(z1, z);
  // the navigator loads it; a policy of another kind or layout is refused with the file's name
  EXPECT_NO_THROW(load_teacher_policy(dir / "policy.safetensors"));
  ClassicConfig ec;
  auto cart = make_cartpole(ec);
  PpoTrainer ct(*cart, small_config("cartpole", 1), dir / "cart");
  ct.train(false);
  try {
    load_teacher_policy(dir / "cart" / "policy.safetensors");
    FAIL() << "a cart-pole policy was taken for a teacher";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("not a high-level teacher"), std::string::npos) << e.what();
  }
  SafetensorsFile broken = p.file();
  for (auto& tensor : broken.tensors) {
    if (tensor.name == "spatial.map3d.0.weight") tensor.shape = {16, 12, 3, 3}, tensor.data.resize(16 * 12 * 9);
  }
  save_safetensors(broken, dir / "broken.safetensors");
  EXPECT_THROW(PolicyFile::load(dir / "broken.safetensors"), Error);
  EXPECT_THROW(load_teacher_policy(dir / "missing.safetensors"), UsageError);
}

// issue #44: the teacher with memory, the visits channel read as M_2.5D's second channel; resumed
// from a checkpoint without it (ppo.resume_widening), it acts as that checkpoint did, whatever the
// channel holds; trained on, its export runs the two-channel convolution as libtorch does
TEST(Trainer, AVisitsChannelWidensACheckpointAndExportsAsLibtorchRunsIt) {
  const testing::TempDir dir("rl_widen_visits");
  SmallTeacher plain = small_teacher();
  PpoTrainer before(*plain.env, plain.config, dir / "plain");
  before.train(false);
  NavigationConfig nc = plain.env->config();
  nc.visit_channel = true;
  NavigationEnv env(nc, 4, 1);
  ASSERT_EQ(&env.obs_layout(), &navigation_teacher_visits_layout());
  TrainConfig wide = plain.config;
  wide.ppo.network.spatial.extra2d = {"visits25d"};
  wide.ppo.network.encoder_slices = {"map3d", "map25d", "visits25d"};
  wide.ppo.resume_widening = {"visits25d"};
  wide.ppo.unnormalized_slices.push_back("visits25d");  // in [0, 1], as the maps
  wide.iterations = 3;
  std::filesystem::create_directories(dir / "wide");
  std::filesystem::copy_file(dir / "plain" / "checkpoint.pt", dir / "wide" / "checkpoint.pt");
  PpoTrainer after(env, wide, dir / "wide");
  after.resume();
  // the same state in both layouts, the visits channel random
  const ObsLayout &pl = navigation_teacher_layout(), &vl = navigation_teacher_visits_layout();
  std::vector<float> all(4 * pl.size()), all_crit(4 * pl.size());
  plain.env->observe(all.data(), all_crit.data());
  Rng rng(7, 8);
  const std::vector<float> narrow(all.begin(), all.begin() + pl.size());
  std::vector<float> widened(vl.size());
  for (const ObsSlice& sl : vl.slices) {
    for (int k = 0; k < sl.size; ++k) {
      widened[sl.offset + k] = sl.name == "visits25d" ? static_cast<float>(rng.uniform(0, 1)) : narrow[pl.at(sl.name).offset + k];
    }
  }
  const auto a0 = before.act_deterministic(torch::tensor(narrow).unsqueeze(0));
  const auto a1 = after.act_deterministic(torch::tensor(widened).unsqueeze(0));
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(a1[0][k].item<float>(), a0[0][k].item<float>(), 1e-5) << "channel " << k;
  // a checkpoint of neither size is refused by name
  TrainConfig other = wide;
  other.ppo.resume_widening = {"map25d"};
  std::filesystem::create_directories(dir / "other");
  std::filesystem::copy_file(dir / "plain" / "checkpoint.pt", dir / "other" / "checkpoint.pt");
  PpoTrainer refused(env, other, dir / "other");
  EXPECT_THROW(refused.resume(), Error);
  // trained on: the channel's weights move, and the exported file runs as libtorch
  after.train(false);
  const PolicyFile p = PolicyFile::load(dir / "wide" / "policy.safetensors");
  p.require_layout(vl);
  const NamedTensor& w = p.file().at("spatial.map25d.0.weight");
  ASSERT_EQ(w.shape[1], 2);
  float moved = 0;
  for (int64_t o = 0; o < w.shape[0]; ++o) {
    for (int k = 0; k < 9; ++k) moved = std::max(moved, std::abs(w.data[(o * 2 + 1) * 9 + k]));
  }
  EXPECT_GT(moved, 0.0f) << "the visits channel's weights stayed at zero";
  const torch::Tensor x = normalised_input(p, widened);
  const auto ref = after.policy()->action_mean(x);
  const auto mine = p.act(widened);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(mine[k], ref[0][k].item<float>(), 2e-4) << "channel " << k;
  EXPECT_NO_THROW(load_teacher_policy(dir / "wide" / "policy.safetensors"));
}

TEST(Student, StartsAsTheTeacherAndItsExportsMatchLibtorch) {
  const testing::TempDir dir("rl_student");
  LocomotionConfig lc;
  lc.flat = true;
  lc.dr_preset = "none";
  // a small teacher of the shipped form: encoder over the domain and the height scan
  LocomotionEnv teacher_env(lc, 4, 1);
  TrainConfig tc = small_config("locomotion", 1);
  tc.num_envs = 4;
  tc.ppo.steps_per_env = 4;
  tc.ppo.minibatches = 1;
  tc.ppo.network.encoder_slices = {"domain", "height_scan"};
  tc.ppo.network.encoder_hidden = {16};
  tc.ppo.network.latent = 6;
  PpoTrainer pt(teacher_env, tc, dir / "teacher");
  pt.train(false);
  // the student's env: o = [o_p^4, c], the teacher's state in the critic slot
  lc.student_history = 4;
  LocomotionEnv env(lc, 4, 2);
  StudentTrainConfig sc;
  sc.task = "locomotion";
  sc.teacher = dir / "teacher" / "policy.safetensors";
  sc.num_envs = 4;
  sc.iterations = 2;
  sc.steps_per_env = 4;
  sc.dataset_size = 32;
  sc.minibatch = 8;
  sc.updates_per_iteration = 2;
  sc.network.motion_history = 2;
  sc.network.domain_hidden = {16};
  sc.network.motion_hidden = {8};
  sc.source_yaml = "task: locomotion\n";
  StudentTrainer st(env, sc, dir / "student");
  const int od = env.obs_layout().size(), cd = env.critic_layout().size(), P = 57;
  std::vector<float> obs(4 * od), crit(4 * cd);
  env.observe(obs.data(), crit.data());
  const auto o = st.normalize(torch::from_blob(obs.data(), {4, od}).clone());
  const auto labels = st.teacher().label(torch::from_blob(crit.data(), {4, cd}).clone());
  {
    // given the teacher's x_m and z_d, the student's backbone is the teacher (same normalisation)
    torch::NoGradGuard g;
    const auto in = torch::cat({o.slice(1, 0, P), o.slice(1, 4 * P, 4 * P + 5), labels.motion, labels.latent}, 1);
    EXPECT_LT((st.student()->backbone->forward(in) - labels.action).abs().max().item<float>(), 1e-5);
    const PolicyFile tf = PolicyFile::load(sc.teacher);
    const std::vector<float> s0(crit.begin(), crit.begin() + cd);
    const std::vector<float> a0 = tf.act(s0);
    for (int k = 0; k < 12; ++k) EXPECT_NEAR(a0[k], labels.action[0][k].item<float>(), 1e-4);
  }
  st.train(false);
  EXPECT_EQ(st.samples(), 2 * 4 * 4);
  const PolicyFile p = PolicyFile::load(dir / "student" / "student.safetensors");
  p.require_layout(env.obs_layout());
  ASSERT_TRUE(p.has_estimator("motion"));
  EXPECT_EQ(p.latent_dim(), 6);
  env.observe(obs.data(), crit.data());
  const std::vector<float> o0(obs.begin(), obs.begin() + od);
  torch::NoGradGuard g;
  const auto ref = st.student()->forward(st.normalize(torch::tensor(o0).unsqueeze(0)));
  const auto a = p.act(o0), z = p.latent(o0), m = p.estimate("motion", o0);
  for (int k = 0; k < 12; ++k) EXPECT_NEAR(a[k], ref.action[0][k].item<float>(), 1e-4);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(z[k], ref.latent[0][k].item<float>(), 1e-4);
  // the motion estimator alone answers in x_m's units: the teacher's normalisation undone
  const PolicyFile me = PolicyFile::load(dir / "student" / "motion_estimator.safetensors");
  const auto mx = me.act(std::vector<float>(o0.begin(), o0.begin() + 2 * P));
  const TorchTeacher& t = st.teacher();
  for (int k = 0; k < 5; ++k) {
    const int i = t.motion.offset + k;
    const float want = m[k] * (std::sqrt(t.var[i].item<float>()) + t.eps) + t.mean[i].item<float>();
    EXPECT_NEAR(mx[k], want, 1e-4);
  }
  // a student env whose teacher state is not the teacher's layout is refused
  LocomotionConfig wrong = lc;
  wrong.student_history = 0;
  LocomotionEnv teacher_only(wrong, 4, 3);
  EXPECT_THROW(StudentTrainer(teacher_only, sc, dir / "wrong"), Error);
}

TEST(Trainer, NonFiniteObservationsAreReported) {
  struct BadEnv : VecEnv {
    ObsLayout l = ObsLayout::sequential("bad", {{"x", 2}});
    int num_envs() const override { return 2; }
    int action_dim() const override { return 1; }
    const ObsLayout& obs_layout() const override { return l; }
    void reset(const std::vector<int>&) override {}
    void observe(float* o, float* c) const override {
      o[0] = 0, o[1] = 0, o[2] = NAN, o[3] = 0;
      std::copy(o, o + 4, c);
    }
    void step(const float*, StepResult& r) override {
      r.rewards.assign(2, 0);
      r.terminated.assign(2, 0);
      r.truncated.assign(2, 0);
    }
    std::string save_state() const override { return ""; }
    void load_state(const std::string&) override {}
  } env;
  const testing::TempDir dir("rl_bad");
  PpoTrainer t(env, small_config("bad", 1), dir);
  try {
    t.train(false);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("env 1"), std::string::npos);
  }
}

TEST(Blas, LibtorchRunsOnOpenblas) {
  // a matrix product makes sure the blas is loaded; scripts/setup installs openblas
  const auto m = torch::ones({64, 64}).mm(torch::ones({64, 64}));
  EXPECT_EQ(m[0][0].item<float>(), 64.0f);
  EXPECT_NE(loaded_blas(), "");
  EXPECT_FALSE(reference_blas_loaded()) << "loaded: " << loaded_blas();
}

TEST(Modules, AConvEncoderRunInPiecesGivesTheWholeBatchsValuesAndGradients) {
  // a batch over the piece size runs in pieces (glibc's mmap threshold: kConvPieceBytes); the
  // outputs and the weights' gradients are the whole batch's
  torch::manual_seed(4);
  ConvEncoderConfig c;
  c.channels = {4, 8}, c.kernels = {3, 3}, c.strides = {2, 2}, c.latent = 6;
  ConvEncoder2d whole(1, 21, 33, c), pieces(1, 21, 33, c);
  torch::NoGradGuard copy;
  for (size_t k = 0; k < whole->parameters().size(); ++k) pieces->parameters()[k].copy_(whole->parameters()[k]);
  ASSERT_EQ(whole->largest_activation, 4 * 10 * 16);  // the first layer's output: 4 x 10 x 16
  pieces->piece_bytes = 3 * whole->largest_activation * sizeof(float);  // 3 images a piece: 17 -> 6 pieces
  const auto x = torch::randn({17, 1, 21, 33});
  torch::Tensor yw, yp;
  {
    at::AutoGradMode on(true);
    yw = whole->forward(x), yp = pieces->forward(x);
    (yw * yw).sum().backward();
    (yp * yp).sum().backward();
  }
  EXPECT_EQ(yp.sizes(), (std::vector<int64_t>{17, 6}));
  EXPECT_LT((yw - yp).abs().max().item<float>(), 1e-5f);
  for (size_t k = 0; k < whole->parameters().size(); ++k) {
    const auto& gw = whole->parameters()[k].grad();
    const auto& gp = pieces->parameters()[k].grad();
    EXPECT_LT((gw - gp).abs().max().item<float>(), 1e-4f * (1.0f + gw.abs().max().item<float>())) << k;
  }
}

TEST(Modules, AConvEncoderRunsChannelsLastWithTheValuesOfItsNchwInput) {
  // channels_last gives a one-channel batch (the 2.5d map, depth frames) strides that say
  // channels-last, which contiguous(ChannelsLast) does not; the encoder's outputs are those of the
  // same convolutions on the nchw input
  const auto x = torch::randn({5, 1, 9, 13});
  ASSERT_NE(x.suggest_memory_format(), at::MemoryFormat::ChannelsLast);
  ASSERT_NE(x.contiguous(at::MemoryFormat::ChannelsLast).suggest_memory_format(),
            at::MemoryFormat::ChannelsLast);
  const auto cl = channels_last(x);
  EXPECT_EQ(cl.suggest_memory_format(), at::MemoryFormat::ChannelsLast);
  EXPECT_TRUE(torch::equal(cl, x));
  const auto x3 = torch::randn({4, 3, 7, 6});
  EXPECT_EQ(channels_last(x3).suggest_memory_format(), at::MemoryFormat::ChannelsLast);
  EXPECT_TRUE(torch::equal(channels_last(x3), x3));
  torch::manual_seed(5);
  ConvEncoderConfig c;
  c.channels = {4, 8}, c.kernels = {3, 3}, c.strides = {2, 1}, c.latent = 6;
  ConvEncoder2d encoder(1, 9, 13, c);
  torch::NoGradGuard no_grad;
  // the same layers on the nchw input (libtorch's other kernel)
  const auto expected = encoder->project->forward(encoder->convs->forward(x).flatten(1));
  EXPECT_LT((encoder->forward(x) - expected).abs().max().item<float>(), 1e-5f);
}

TEST(Modules, EncodersAndBackbonesHaveThePapersShapes) {
  // the depth image (1 x 180 x 320), M_2.5D (1 x 31 x 21) and M_3D (1 x 14 x 11 x 11) to z in R^32
  ConvEncoderConfig depth;
  depth.channels = {8, 16, 16};
  ConvEncoder2d image(1, 180, 320, depth);
  EXPECT_EQ(image->forward(torch::zeros({2, 1, 180, 320})).sizes(), (std::vector<int64_t>{2, 32}));
  ConvEncoderConfig small;
  small.kernels = {3, 3};
  small.strides = {1, 2};
  small.channels = {8, 16};
  ConvEncoder2d map25(1, 31, 21, small);
  EXPECT_EQ(map25->forward(torch::zeros({3, 1, 31, 21})).sizes(), (std::vector<int64_t>{3, 32}));
  ConvEncoder3d map3(1, 14, 11, 11, small);
  EXPECT_EQ(map3->forward(torch::zeros({3, 1, 14, 11, 11})).sizes(), (std::vector<int64_t>{3, 32}));
  EXPECT_THROW(ConvEncoder2d(1, 4, 4, depth), std::invalid_argument);
  // an encoder of slice [57, 57 + 20) composed with a backbone, and gradients reach both
  LatentPolicy pol(90, 57, 20, std::vector<int>{64}, 32, std::vector<int>{128, 64}, 12);
  const auto obs = torch::randn({5, 90});
  const auto out = pol->forward(obs);
  EXPECT_EQ(out.sizes(), (std::vector<int64_t>{5, 12}));
  out.sum().backward();
  EXPECT_GT(pol->encoder->layers->parameters()[0].grad().abs().sum().item<float>(), 0.0f);
  EXPECT_GT(pol->backbone->layers->parameters()[0].grad().abs().sum().item<float>(), 0.0f);
  // the encoded slice alone drives the latent
  auto other = obs.clone();
  other.narrow(1, 0, 57).fill_(3.0);
  EXPECT_TRUE(torch::allclose(pol->encode(obs), pol->encode(other)));
}

TEST(Dagger, TheLossSumsTheActionAndLatentErrors) {
  const auto a = torch::tensor({{1.0, 2.0}}), al = torch::tensor({{0.0, 0.0}});
  const auto z = torch::tensor({{1.0, 1.0, 1.0}}), zl = torch::tensor({{0.0, 0.0, 2.0}});
  EXPECT_NEAR(distillation_loss(a, al).item<double>(), 5.0, 1e-9);
  EXPECT_NEAR(distillation_loss(a, al, z, zl).item<double>(), 8.0, 1e-9);
}

// issue #19: the variance-scaled term is the share of the label's variance left unexplained, the same
// for a channel in any unit
TEST(Dagger, TheVarianceScaledTermIsUnitFree) {
  const auto label = torch::tensor({{0.0, 0.0}, {2.0, 20.0}}), mean = torch::tensor({{1.0, 10.0}, {1.0, 10.0}});
  const auto var = label.var(0);  // 2 and 200
  // predicting the mean leaves half of each channel's sample variance (n - 1 = 1) unexplained
  EXPECT_NEAR(unexplained_share(mean, label, var).item<double>(), 0.5, 1e-6);
  EXPECT_NEAR(unexplained_share(label, label, var).item<double>(), 0.0, 1e-9);
  // an error of a tenth of each channel's spread weighs the same in either channel
  const auto off = label + torch::tensor({{0.2, 2.0}});
  const double both = unexplained_share(off, label, var).item<double>();
  const double first = unexplained_share(off.slice(1, 0, 1), label.slice(1, 0, 1), var.slice(0, 0, 1)).item<double>();
  EXPECT_NEAR(both, first, 1e-6);
}

TEST(Tasks, UnknownTaskIsAUsageError) {
  EXPECT_THROW(make_task("walker", ConfigReader::parse("a: 1\n", "x"), 2, 0), UsageError);
  EXPECT_EQ(make_task("pendulum-partial", ConfigReader::parse("a: 1\n", "x"), 2, 0)->obs_layout().size(), 2);
}

}  // namespace hipan
