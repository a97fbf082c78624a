// issue #43: training and evaluation take one path into the high level. On the same tier state, the
// navigation task's observation (what a policy trains on) and the HiPAN navigators' input (what it
// runs on in the benchmark: EpisodeObserver, then the navigator) are the same floats, on the body
// tier and on the physics tier, for the teacher and for the student.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "../test_worlds.h"
#include "hipan/eval/evaluation.h"
#include "hipan/nav/hipan_student.h"
#include "hipan/nav/hipan_teacher.h"
#include "hipan/robot/obs_layout.h"
#include "hipan/rl/policy_file.h"
#include "hipan/rl/safetensors.h"
#include "hipan/tasks/navigation.h"

namespace hipan {
namespace {

// the env's problem of robot i as a benchmark task (its goal's z: the ground under it)
NavTask task_of(const NavigationEnv& env, int i) {
  const NavProblem& p = env.problem(i);
  NavTask t;
  t.id = i;
  t.band = {0, 30};
  t.start = p.start;
  t.goal = {p.goal.x(), p.goal.y(), env.tier(i).ground_at(p.goal.x(), p.goal.y())};
  t.shortest_path_m = p.length;
  return t;
}

// runs the env and, beside it, a navigator on each robot's tier through the evaluation's observer,
// the env driven by the actions the navigators' policy chose; returns the steps compared
template <class Nav>
int compare_paths(NavigationConfig c, const std::shared_ptr<const PolicyFile>& policy, bool recurrent) {
  const EvalConfig eval = EvalConfig::load_default();
  c.worlds = {testing::walled_world()};
  c.bands = {{3, 6}};
  c.problems_per_band = 6;
  c.curriculum.enabled = false;    // the final goal, as the benchmark gives it
  c.response_randomisation = 0;
  c.maps = eval.maps;
  c.physics.share = 0.5;           // robot 1 in mujoco, robot 0 on the body tier
  const int N = 2, T = 12;
  NavigationEnv env(c, N, 11);
  EXPECT_FALSE(env.on_physics(0));
  EXPECT_TRUE(env.on_physics(1));
  TaskSet tasks;
  tasks.world_family = c.worlds[0].family, tasks.world_seed = c.worlds[0].seed;
  for (int i = 0; i < N; ++i) tasks.tasks.push_back(task_of(env, i));
  auto world = NavWorld::from(c.worlds[0], tasks, eval.planner());
  std::vector<std::unique_ptr<Nav>> navs;
  std::vector<std::unique_ptr<EpisodeObserver>> observers;
  std::vector<std::vector<float>> memory(N);
  for (int i = 0; i < N; ++i) {
    navs.push_back(std::make_unique<Nav>(policy));
    if (navs[i]->needs().depth) world->ensure_renderer(fitted_camera(eval.camera, navs[i]->needs()));
    navs[i]->reset({tasks.tasks[i].start, {tasks.tasks[i].goal.x(), tasks.tasks[i].goal.y()}, 0, c.worlds[0].size});
    observers.push_back(std::make_unique<EpisodeObserver>(*world, navs[i]->needs(), eval));
    if (recurrent) memory[i].assign(policy->memory_dim(), 0.0f);
  }
  const int d = env.obs_layout().size();
  std::vector<float> obs(static_cast<size_t>(N) * d), critic(static_cast<size_t>(N) * env.critic_layout().size());
  std::vector<float> actions(N * kNumCommands);
  Command last{};
  int compared = 0;
  bool saw_visits = false;  // the visits channel (if the layout has it) held counts at some step
  StepResult res;
  for (int t = 0; t < T; ++t) {
    env.observe(obs.data(), critic.data());
    for (int i = 0; i < N; ++i) {
      const NavObservation& o = observers[i]->observe(env.tier(i), tasks.tasks[i], t * 0.1, last);
      navs[i]->act(o);
      const std::vector<float> trained(obs.begin() + i * d, obs.begin() + (i + 1) * d);
      const std::vector<float>& ran = navs[i]->last_input();
      EXPECT_EQ(ran.size(), trained.size());
      int differ = 0;
      for (size_t k = 0; k < std::min(ran.size(), trained.size()); ++k) differ += ran[k] != trained[k];
      EXPECT_EQ(differ, 0) << "robot " << i << " (" << env.tier(i).name() << " tier), step " << t;
      if (env.obs_layout().has("visits25d")) {
        const ObsSlice& v = env.obs_layout().at("visits25d");
        saw_visits = saw_visits || std::any_of(trained.begin() + v.offset, trained.begin() + v.offset + v.size,
                                               [](float x) { return x > 0; });
      }
      ++compared;
      // the env takes the action the navigator's policy chose on that input
      const std::vector<float> a = recurrent ? policy->act(ran, memory[i]) : policy->act(ran);
      std::copy(a.begin(), a.end(), actions.begin() + i * kNumCommands);
    }
    env.step(actions.data(), res);
    const bool ended = std::any_of(res.terminated.begin(), res.terminated.end(), [](uint8_t x) { return x; }) ||
                       std::any_of(res.truncated.begin(), res.truncated.end(), [](uint8_t x) { return x; });
    if (ended) break;  // a new episode: the navigators' would have been reset
  }
  if (env.obs_layout().has("visits25d")) EXPECT_TRUE(saw_visits) << "the visits channel stayed empty";
  return compared;
}

// the shipped teacher (v3, issue #44) reads the visits channel; a teacher without it (v1-v2f's
// layout) is the same file narrowed: M_2.5D's first convolution keeps its first input channel's
// weights, and the channel's dims leave the normaliser and the layout
std::shared_ptr<const PolicyFile> teacher_without_visits() {
  SafetensorsFile f = PolicyFile::load(default_teacher_policy()).file();
  const ObsLayout& plain = navigation_teacher_layout();
  const ObsLayout& vl = navigation_teacher_visits_layout();
  const int at = vl.at("visits25d").offset, added = vl.at("visits25d").size;
  for (NamedTensor& t : f.tensors) {
    if (t.name == "spatial.map25d.0.weight") {
      EXPECT_EQ(t.shape[1], 2);
      const int64_t out = t.shape[0], k = t.shape[2] * t.shape[3];
      std::vector<float> w;
      for (int64_t o = 0; o < out; ++o) w.insert(w.end(), t.data.begin() + o * 2 * k, t.data.begin() + o * 2 * k + k);
      t.data = w, t.shape[1] = 1;
    } else if (t.name == "obs_norm.mean" || t.name == "obs_norm.var") {
      t.data.erase(t.data.begin() + at, t.data.begin() + at + added);
      t.shape[0] -= added;
    }
  }
  nlohmann::json arch = nlohmann::json::parse(f.metadata.at("architecture"));
  arch["obs_dim"] = plain.size();
  arch["encoder"]["size"] = arch["spatial"]["size"] = plain.at("map3d").size + plain.at("map25d").size;
  arch["spatial"]["channels2d"] = 1;
  f.metadata["architecture"] = arch.dump();
  nlohmann::json slices = nlohmann::json::array();
  for (const ObsSlice& sl : plain.slices) slices.push_back({{"name", sl.name}, {"offset", sl.offset}, {"size", sl.size}});
  f.metadata["obs_layout"] = nlohmann::json({{"name", plain.name}, {"slices", slices}}).dump();
  return std::make_shared<const PolicyFile>(PolicyFile::parse(safetensors_bytes(f), "teacher without visits"));
}

TEST(OnePath, TheTeachersTrainingAndEvaluationInputsAreTheSameOnBothTiers) {
  NavigationConfig c;
  const auto policy = teacher_without_visits();
  EXPECT_EQ(policy->obs_dim(), navigation_teacher_layout().size());
  EXPECT_GE(compare_paths<HipanTeacherNavigator>(c, policy, false), 2 * 8);
}

// the shipped teacher keeps the episode's state count as training did (issue #44)
TEST(OnePath, TheTeacherWithVisitsCountsAsTrainingDid) {
  NavigationConfig c;
  c.visit_channel = true;
  const auto policy = load_teacher_policy(default_teacher_policy());
  EXPECT_EQ(policy->obs_dim(), navigation_teacher_visits_layout().size());
  EXPECT_GE(compare_paths<HipanTeacherNavigator>(c, policy, false), 2 * 8);
}

TEST(OnePath, TheStudentsTrainingAndEvaluationInputsAreTheSameOnBothTiers) {
  NavigationConfig c;
  c.student.enabled = true;
  c.student.augment = false;  // training's augmentation is random by design; without it the image is the render
  const auto policy = load_student_policy(default_student_policy());
  const auto [h, w] = policy->depth_shape();
  c.student.depth_height = h, c.student.depth_width = w;
  EXPECT_GE(compare_paths<HipanStudentNavigator>(c, policy, true), 2 * 8);
}

}  // namespace
}  // namespace hipan
