// the high-level student's network (issue #21): its torch-free export runs the cnn, the gru and the
// backbone as libtorch does, step by step with a memory the caller owns; its normaliser passes the
// depth image through and reads the teacher's statistics for the rest.
#include <ATen/CPUGeneratorImpl.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <filesystem>

#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/nav/hipan_teacher.h"
#include "hipan/rl/nav_student.h"
#include "hipan/rl/policy_file.h"
#include "hipan/rl/student.h"
#include "hipan/robot/obs_layout.h"
#include "../test_dirs.h"

namespace hipan {

namespace fs = std::filesystem;

namespace {

struct SmallStudent {
  static constexpr int kH = 24, kW = 40, kLatent = 8, kActions = 5;
  ObsLayout layout = navigation_student_layout(kH, kW);
  int rest = layout.size() - kH * kW;
  NavStudentNetworkConfig config{{{4, 8}, {5, 3}, {2, 2}, 16}, 12};
  torch::Generator gen = at::make_generator<at::CPUGeneratorImpl>(3);
  NavStudent net{nullptr};
  torch::Tensor mean, var;
  double eps = 1e-2;
  SmallStudent() {
    net = NavStudent(kH, kW, rest, kLatent, std::vector<int>{16, 16}, kActions, config);
    init_linear_layers(*net, gen);
    mean = torch::rand({layout.size()}, gen) - 0.5;
    var = torch::rand({layout.size()}, gen) + 0.5;
  }
  torch::Tensor normalize(const torch::Tensor& x) const { return (x - mean) / (var.sqrt() + eps); }
};

}  // namespace

TEST(NavStudent, TheExportedStudentRunsAsLibtorchOverATwentyStepSequenceWithAReset) {
  SmallStudent s;
  const int T = 20, N = 3;
  const auto raw = torch::rand({T, N, s.layout.size()}, s.gen);
  auto dones = torch::zeros({T, N});
  dones[8][1] = 1.0;  // robot 1's episode ends at step 8: step 9 starts from a cleared memory
  auto memory = s.net->initial_memory(N);
  torch::NoGradGuard guard;
  const auto out = s.net->forward(s.normalize(raw), memory, dones);
  const testing::TempDir dir("nav_student_export");
  save_safetensors(nav_student_file(s.net, s.layout, s.mean, s.var, s.eps, {{"task", "navigation-student"}}),
                   dir / "student.safetensors");
  const PolicyFile p = PolicyFile::load(dir / "student.safetensors");
  ASSERT_TRUE(p.recurrent());
  EXPECT_EQ(p.memory_dim(), 12);
  EXPECT_EQ(p.depth_offset(), 0);
  EXPECT_EQ(p.depth_shape(), (std::array<int, 2>{SmallStudent::kH, SmallStudent::kW}));
  double worst = 0;
  for (int i = 0; i < N; ++i) {
    std::vector<float> m(p.memory_dim(), 0.0f), z;
    for (int t = 0; t < T; ++t) {
      const auto row = raw[t][i].contiguous();
      const std::vector<float> o(row.data_ptr<float>(), row.data_ptr<float>() + row.numel());
      const std::vector<float> a = p.act(o, m, &z);
      for (int k = 0; k < SmallStudent::kActions; ++k) {
        worst = std::max(worst, std::abs(static_cast<double>(a[k]) - out.action[t][i][k].item<double>()));
      }
      for (int k = 0; k < SmallStudent::kLatent; ++k) {
        worst = std::max(worst, std::abs(static_cast<double>(z[k]) - out.latent[t][i][k].item<double>()));
      }
      if (dones[t][i].item<float>() > 0.5f) std::fill(m.begin(), m.end(), 0.0f);
    }
  }
  EXPECT_LT(worst, 1e-4);
  // without the reset, robot 1's step 9 differs: the memory matters
  std::vector<float> m(p.memory_dim(), 0.0f);
  std::vector<float> a9;
  for (int t = 0; t <= 9; ++t) {
    const auto row = raw[t][1].contiguous();
    a9 = p.act(std::vector<float>(row.data_ptr<float>(), row.data_ptr<float>() + row.numel()), m);
  }
  double diff = 0;
  for (int k = 0; k < SmallStudent::kActions; ++k) diff += std::abs(a9[k] - out.action[9][1][k].item<float>());
  EXPECT_GT(diff, 1e-4);
}

TEST(NavStudent, OneSeedGivesOneStudentTheGruIncluded) {
  SmallStudent a, b;
  const auto pa = a.net->parameters(), pb = b.net->parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (size_t k = 0; k < pa.size(); ++k) EXPECT_TRUE(torch::equal(pa[k], pb[k])) << "parameter " << k;
}

TEST(NavStudent, TheExportedStudentRefusesAStatelessCallAWrongMemoryAndAWrongFrame) {
  SmallStudent s;
  const testing::TempDir dir("nav_student_refusals");
  save_safetensors(nav_student_file(s.net, s.layout, s.mean, s.var, s.eps, {}), dir / "student.safetensors");
  const PolicyFile p = PolicyFile::load(dir / "student.safetensors");
  const std::vector<float> obs(s.layout.size(), 0.5f);
  EXPECT_THROW(p.act(obs), Error);
  std::vector<float> small(p.memory_dim() - 1, 0.0f), ok(p.memory_dim(), 0.0f);
  EXPECT_THROW(p.act(obs, small), Error);
  EXPECT_THROW(p.act(std::vector<float>(s.layout.size() - 1, 0.5f), ok), Error);  // a frame of the wrong size
  EXPECT_NO_THROW(p.act(obs, ok));
  // a feed-forward policy keeps no memory
  const PolicyFile teacher = PolicyFile::load(default_teacher_policy());
  std::vector<float> none;
  EXPECT_THROW(teacher.act(std::vector<float>(teacher.obs_dim(), 0.0f), none), Error);
  EXPECT_EQ(teacher.memory_dim(), 0);
}

TEST(NavStudent, TheNormaliserPassesTheDepthThroughAndReadsTheTeachersStatistics) {
  const PolicyFile teacher = PolicyFile::load(default_teacher_policy());
  const ObsLayout layout = navigation_student_layout(45, 80);
  const auto [mean, var] = student_normalizer_from_teacher(teacher, layout);
  const double eps = 1e-2;  // the teacher's
  const auto x = torch::rand({layout.size()});
  const auto y = (x - mean) / (var.sqrt() + eps);
  const ObsSlice& d = layout.at("depth");
  EXPECT_LT((y.slice(0, d.offset, d.offset + d.size) - x.slice(0, d.offset, d.offset + d.size)).abs().max().item<double>(),
            1e-6);
  const ObsSlice& g = layout.at("goal_body");
  const ObsSlice& tg = teacher.layout().at("subgoal_body");
  const ObsSlice& h = layout.at("height");
  const ObsSlice& th = teacher.layout().at("height");
  const NamedTensor& tm = teacher.file().at("obs_norm.mean");
  const NamedTensor& tv = teacher.file().at("obs_norm.var");
  for (int k = 0; k < 3; ++k) {
    EXPECT_FLOAT_EQ(mean[g.offset + k].item<float>(), tm.data[tg.offset + k]);
    EXPECT_FLOAT_EQ(var[g.offset + k].item<float>(), tv.data[tg.offset + k]);
  }
  EXPECT_FLOAT_EQ(mean[h.offset].item<float>(), tm.data[th.offset]);
  // a student backbone of the teacher's shape takes the teacher's actor exactly
  Mlp backbone(18 + teacher.latent_dim(), std::vector<int>{256, 128, 64}, 5);
  EXPECT_NO_THROW(copy_actor_from_file(teacher, backbone));
  Mlp other(18 + teacher.latent_dim(), std::vector<int>{64, 64}, 5);
  EXPECT_THROW(copy_actor_from_file(teacher, other), Error);
}

TEST(NavStudent, BothStudentsReadTheirDaggerSectionThroughOneCheckedReader) {
  const auto read_nav = [](const std::string& dagger) {
    return NavStudentTrainConfig::from_config(ConfigReader::parse("task: navigation\ndagger:\n" + dagger, "nav.yaml"));
  };
  const auto read_low = [](const std::string& dagger) {
    return StudentTrainConfig::from_config(ConfigReader::parse("task: locomotion\ndagger:\n" + dagger, "low.yaml"));
  };
  // each student keeps its own defaults
  const NavStudentTrainConfig nav = read_nav("  teacher: t.safetensors\n");
  EXPECT_EQ(nav.steps_per_env, 32);
  EXPECT_DOUBLE_EQ(nav.beta_decay, 0.9);
  const StudentTrainConfig low = read_low("  teacher: t.safetensors\n  beta_decay: 0.5\n");
  EXPECT_EQ(low.steps_per_env, 24);
  EXPECT_DOUBLE_EQ(low.beta_decay, 0.5);
  // a decay above 1 would make beta grow: both refuse it, naming the key
  for (const auto& bad : {"  teacher: t\n  beta_decay: 1.5\n", "  teacher: t\n  beta_start: 2\n",
                          "  teacher: t\n  steps_per_env: 0\n", "  beta_decay: 0.5\n"}) {
    EXPECT_THROW(read_nav(bad), Error) << bad;
    EXPECT_THROW(read_low(bad), Error) << bad;
  }
  try {
    read_nav("  teacher: t\n  beta_decay: 1.5\n");
    ADD_FAILURE() << "a decay of 1.5 was taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("beta_decay"), std::string::npos) << e.what();
  }
}

}  // namespace hipan
