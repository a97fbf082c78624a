// training across processes (issue #47): the launch variables, the process group's collectives,
// the data-parallel helpers against one process with the ranks' data stacked, ppo replicas that
// stay one model, and a rank that stops answering. Ranks are threads here, each with its own
// group over 127.0.0.1 (tests/apps/launch_test.cc runs them as processes).
#include <gtest/gtest.h>
#include <torch/torch.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

#include "../test_dirs.h"
#include "hipan/core/error.h"
#include "hipan/rl/data_parallel.h"
#include "hipan/rl/distributed.h"
#include "hipan/rl/student.h"
#include "hipan/rl/trainer.h"
#include "hipan/tasks/classic.h"
#include "hipan/tasks/locomotion.h"

using namespace hipan;
namespace fs = std::filesystem;

namespace {

// fn(group) on `n` ranks, each a thread with its own group; the first rank's exception is rethrown.
// The groups are left alive (a group whose peer is gone may block in its destructor)
void run_ranks(int n, const std::function<void(ProcessGroup&)>& fn, double timeout_s = 30) {
  const int port = free_loopback_port();
  std::vector<std::exception_ptr> errors(n);
  std::vector<std::thread> threads;
  for (int r = 0; r < n; ++r) {
    threads.emplace_back([&, r] {
      try {
        LaunchEnv e;
        e.world_size = n, e.rank = r, e.local_rank = r, e.master_port = port, e.timeout_s = timeout_s;
        auto* group = new ProcessGroup(e);
        fn(*group);
      } catch (...) {
        errors[r] = std::current_exception();
      }
    });
  }
  for (auto& t : threads) t.join();
  for (auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

struct ScopedEnv {
  explicit ScopedEnv(std::vector<std::pair<const char*, const char*>> vars) : vars_(std::move(vars)) {
    for (const auto& [k, v] : vars_) setenv(k, v, 1);
  }
  ~ScopedEnv() {
    for (const auto& [k, v] : vars_) unsetenv(k);
  }
  std::vector<std::pair<const char*, const char*>> vars_;
};

}  // namespace

TEST(LaunchEnv, NoVariablesIsOneProcess) {
  const LaunchEnv e = LaunchEnv::from_environment();
  EXPECT_EQ(e.world_size, 1);
  EXPECT_EQ(e.rank, 0);
  EXPECT_FALSE(e.distributed());
  EXPECT_EQ(process_group(), nullptr);
}

TEST(LaunchEnv, ReadsTorchrunsVariablesAndRefusesMalformedOnesByName) {
  {
    ScopedEnv env({{"WORLD_SIZE", "4"}, {"RANK", "3"}, {"LOCAL_RANK", "1"}, {"MASTER_ADDR", "10.0.0.2"},
                   {"MASTER_PORT", "29555"}, {"HIPAN_DIST_TIMEOUT", "7.5"}});
    const LaunchEnv e = LaunchEnv::from_environment();
    EXPECT_EQ(e.world_size, 4);
    EXPECT_EQ(e.rank, 3);
    EXPECT_EQ(e.local_rank, 1);
    EXPECT_EQ(e.master_addr, "10.0.0.2");
    EXPECT_EQ(e.master_port, 29555);
    EXPECT_DOUBLE_EQ(e.timeout_s, 7.5);
  }
  auto message = [](std::vector<std::pair<const char*, const char*>> vars) {
    ScopedEnv env(std::move(vars));
    try {
      LaunchEnv::from_environment();
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({{"WORLD_SIZE", "two"}}).find("WORLD_SIZE='two'"), std::string::npos);
  EXPECT_NE(message({{"WORLD_SIZE", "2"}, {"RANK", "2"}}).find("RANK=2"), std::string::npos);
  EXPECT_NE(message({{"MASTER_PORT", "70000"}}).find("MASTER_PORT"), std::string::npos);
  EXPECT_NE(message({{"HIPAN_DIST_TIMEOUT", "-1"}}).find("HIPAN_DIST_TIMEOUT"), std::string::npos);
}

TEST(ProcessGroup, CollectivesAndTheStoreAcrossTwoRanks) {
  if (!distributed_available()) GTEST_SKIP() << "built without libgloo-dev";
  run_ranks(2, [](ProcessGroup& g) {
    std::vector<float> x{1.0f + g.rank(), 10.0f * g.rank()};
    g.all_reduce_sum(x.data(), x.size());
    EXPECT_FLOAT_EQ(x[0], 3.0f);
    EXPECT_FLOAT_EQ(x[1], 10.0f);
    std::vector<double> m{static_cast<double>(g.rank()), -static_cast<double>(g.rank())};
    g.all_reduce_max(m.data(), m.size());
    EXPECT_EQ(m[0], 1.0);
    EXPECT_EQ(m[1], 0.0);
    std::vector<float> b{g.rank() == 0 ? 42.0f : -1.0f};
    g.broadcast(b.data(), 1);
    EXPECT_EQ(b[0], 42.0f);
    if (g.rank() == 1) g.publish("test/bytes", std::string("a\0b", 3));
    if (g.rank() == 0) EXPECT_EQ(g.fetch("test/bytes"), std::string("a\0b", 3));
    g.barrier();
  });
}

TEST(DataParallel, TwoRanksOfBSamplesGiveTheGradientOfOneRankOf2B) {
  if (!distributed_available()) GTEST_SKIP() << "built without libgloo-dev";
  torch::manual_seed(5);
  const auto x = torch::randn({64, 6}), y = torch::randn({64, 2});
  static std::mutex seeding;  // the ranks' threads share torch's global generator
  auto make_net = [] {
    const std::lock_guard<std::mutex> lock(seeding);
    torch::manual_seed(9);
    return torch::nn::Sequential(torch::nn::Linear(6, 16), torch::nn::ELU(), torch::nn::Linear(16, 2));
  };
  // one process, all 64 samples
  auto whole = make_net();
  torch::mse_loss(whole->forward(x), y).backward();
  std::vector<torch::Tensor> expected;
  for (const auto& p : whole->parameters()) expected.push_back(p.grad().clone());
  std::vector<std::vector<torch::Tensor>> got(2);
  std::vector<double> kls(2);
  run_ranks(2, [&](ProcessGroup& g) {
    auto net = make_net();
    const auto part = torch::indexing::Slice(32 * g.rank(), 32 * (g.rank() + 1));
    torch::mse_loss(net->forward(x.index({part})), y.index({part})).backward();
    double kl = g.rank() == 0 ? 0.01 : 0.03;
    EXPECT_TRUE(average_gradients(&g, net->parameters(), true, kl));
    kls[g.rank()] = kl;
    for (const auto& p : net->parameters()) got[g.rank()].push_back(p.grad().clone());
  });
  for (int r = 0; r < 2; ++r) {
    EXPECT_NEAR(kls[r], 0.02, 1e-7);
    for (size_t i = 0; i < expected.size(); ++i) {
      EXPECT_TRUE(torch::allclose(got[r][i], expected[i], 1e-5, 1e-6)) << "rank " << r << " parameter " << i;
    }
  }
}

TEST(DataParallel, ARankWithANonFiniteLossMakesEveryRankSkipTheStep) {
  if (!distributed_available()) GTEST_SKIP() << "built without libgloo-dev";
  std::vector<int> applied(2, -1);
  run_ranks(2, [&](ProcessGroup& g) {
    auto w = torch::ones({3}, torch::requires_grad());
    (w * 2).sum().backward();
    double kl = 0;
    applied[g.rank()] = average_gradients(&g, {w}, g.rank() == 0, kl);
  });
  EXPECT_EQ(applied[0], 0);
  EXPECT_EQ(applied[1], 0);
}

TEST(DataParallel, NormalisersAndAdvantagesSeeEveryRanksBatch) {
  if (!distributed_available()) GTEST_SKIP() << "built without libgloo-dev";
  torch::manual_seed(2);
  const auto a = torch::randn({10, 4}) * 3 + 1, b = torch::randn({10, 4}) - 2;
  const auto adv = torch::randn({20});
  Normalizer whole(4);
  whole->update(torch::cat({a, b}));
  const auto adv_whole = (adv - adv.mean()) / (adv.std() + 1e-8);
  std::vector<Normalizer> per{Normalizer(4), Normalizer(4)};
  std::vector<torch::Tensor> adv_per(2);
  run_ranks(2, [&](ProcessGroup& g) {
    const int r = g.rank();
    update_normalizers(&g, {&per[r]}, {r == 0 ? a : b});
    adv_per[r] = normalize_across_ranks(&g, adv.slice(0, 10 * r, 10 * (r + 1)));
  });
  for (int r = 0; r < 2; ++r) {
    EXPECT_TRUE(torch::allclose(per[r]->mean, whole->mean, 1e-5, 1e-6)) << r;
    EXPECT_TRUE(torch::allclose(per[r]->var, whole->var, 1e-5, 1e-6)) << r;
    EXPECT_EQ(per[r]->count.item<double>(), 20.0);
  }
  EXPECT_TRUE(torch::allclose(torch::cat(adv_per), adv_whole, 1e-5, 1e-6));
}

TEST(DataParallel, ARankThatStopsAnsweringIsAnErrorWithinTheTimeout) {
  if (!distributed_available()) GTEST_SKIP() << "built without libgloo-dev";
  std::string message;
  double waited = 0;
  run_ranks(
      2,
      [&](ProcessGroup& g) {
        if (g.rank() == 1) return;  // joins the group, then never calls the all-reduce
        const auto start = std::chrono::steady_clock::now();
        std::vector<float> x{1};
        try {
          g.all_reduce_sum(x.data(), 1);
        } catch (const Error& e) {
          message = e.what();
        }
        waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      },
      3.0);
  EXPECT_NE(message.find("rank 0 of 2: all-reduce failed"), std::string::npos) << message;
  EXPECT_NE(message.find("HIPAN_DIST_TIMEOUT=3"), std::string::npos) << message;
  EXPECT_LT(waited, 10.0);
}

namespace {

TrainConfig cartpole_config(int iterations) {
  TrainConfig c;
  c.task = "cartpole";
  c.num_envs = 8;
  c.iterations = iterations;
  c.seed = 3;
  c.save_interval = 2;
  c.ppo.network.actor_hidden = {32, 32};
  c.ppo.network.critic_hidden = {32, 32};
  c.source_yaml = "task: cartpole\n";
  return c;
}

std::vector<torch::Tensor> parameters_of(PpoTrainer& t) {
  std::vector<torch::Tensor> p;
  for (const auto& x : t.policy()->parameters()) p.push_back(x.detach().clone());
  return p;
}

}  // namespace

TEST(DataParallel, PpoReplicasStayOneModelAndResumeOnlyWithTheirWorldSize) {
  if (!distributed_available()) GTEST_SKIP() << "built without libgloo-dev";
  const hipan::testing::TempDir dir("dist_ppo");
  std::vector<std::vector<torch::Tensor>> params(2);
  std::vector<int64_t> samples(2);
  // `iterations` by two ranks, resumed from the folders first when asked (rank 1 gets rank 0's
  // checkpoint through the store, its own part from its folder)
  auto train = [&](int iterations, bool resume) {
    run_ranks(2, [&](ProcessGroup& g) {
      ClassicConfig ec;
      ec.num_envs = 8;
      ec.seed = 3 + g.rank();
      auto env = make_cartpole(ec);
      PpoTrainer t(*env, cartpole_config(iterations), dir / std::to_string(g.rank()), &g);
      if (resume) {
        t.resume();
        EXPECT_EQ(t.iteration(), 4);
      }
      t.train(false);
      params[g.rank()] = parameters_of(t);
      samples[g.rank()] = t.last().samples;
    });
    for (size_t i = 0; i < params[0].size(); ++i) EXPECT_TRUE(torch::equal(params[0][i], params[1][i])) << i;
  };
  train(4, false);
  EXPECT_EQ(samples[0], 2 * 4 * 8 * 24);  // every rank's samples
  EXPECT_TRUE(fs::exists(dir / "0" / "checkpoint.pt"));
  EXPECT_FALSE(fs::exists(dir / "1" / "checkpoint.pt"));  // rank 0 alone writes the run's files
  EXPECT_TRUE(fs::exists(dir / "1" / "ranks" / "1.pt"));  // and rank 1 its own part
  EXPECT_FALSE(fs::exists(dir / "1" / "metrics.csv"));
  train(6, true);
  EXPECT_EQ(samples[0], 2 * 6 * 8 * 24);
  // by one process: refused, by name
  ClassicConfig ec;
  ec.num_envs = 8;
  auto env = make_cartpole(ec);
  PpoTrainer one(*env, cartpole_config(8), dir / "0", nullptr);
  try {
    one.resume();
    ADD_FAILURE() << "a 2-rank checkpoint resumed in one process";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("written by a run of 2 ranks, resumed with 1"), std::string::npos) << e.what();
  }
}

TEST(DataParallel, DaggerReplicasStayOneModelAndEachRankKeepsItsCheckpoint) {
  if (!distributed_available()) GTEST_SKIP() << "built without libgloo-dev";
  const hipan::testing::TempDir dir("dist_dagger");
  // a small locomotion teacher of the shipped form, one process
  LocomotionConfig lc;
  lc.flat = true;
  lc.dr_preset = "none";
  LocomotionEnv teacher_env(lc, 4, 1);
  TrainConfig tc = cartpole_config(1);
  tc.task = "locomotion", tc.num_envs = 4, tc.ppo.steps_per_env = 4, tc.ppo.minibatches = 1;
  tc.ppo.network.encoder_slices = {"domain", "height_scan"}, tc.ppo.network.encoder_hidden = {16};
  tc.ppo.network.latent = 6, tc.source_yaml = "task: locomotion\n";
  PpoTrainer(teacher_env, tc, dir / "teacher", nullptr).train(false);
  lc.student_history = 4;
  StudentTrainConfig sc;
  sc.task = "locomotion", sc.teacher = dir / "teacher" / "policy.safetensors", sc.num_envs = 4;
  sc.steps_per_env = 4, sc.dataset_size = 32, sc.minibatch = 8, sc.updates_per_iteration = 2;
  sc.network.motion_history = 2, sc.network.domain_hidden = {16}, sc.network.motion_hidden = {8};
  sc.source_yaml = "task: locomotion\n";
  std::vector<std::vector<torch::Tensor>> params(2);
  for (const int iterations : {2, 3}) {  // trained, then resumed
    run_ranks(2, [&](ProcessGroup& g) {
      LocomotionEnv env(lc, 4, 2 + g.rank());
      StudentTrainConfig c = sc;
      c.iterations = iterations;
      StudentTrainer st(env, c, dir / ("student" + std::to_string(g.rank())), &g);
      if (iterations == 3) st.resume();
      st.train(false);
      EXPECT_EQ(st.samples(), iterations * 2 * 4 * 4);  // every rank's
      params[g.rank()].clear();
      for (const auto& p : st.student()->parameters()) params[g.rank()].push_back(p.detach().clone());
    });
    for (size_t i = 0; i < params[0].size(); ++i) EXPECT_TRUE(torch::equal(params[0][i], params[1][i])) << i;
  }
  EXPECT_TRUE(fs::exists(dir / "student0" / "student.safetensors"));
  EXPECT_FALSE(fs::exists(dir / "student1" / "student.safetensors"));
  EXPECT_TRUE(fs::exists(dir / "student1" / "ranks" / "1.pt"));
  LocomotionEnv env(lc, 4, 2);
  StudentTrainer one(env, sc, dir / "student0", nullptr);
  EXPECT_THROW(one.resume(), UsageError);
}
