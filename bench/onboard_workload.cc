// the `onboard` benchmark (issue #21): what one step of the hierarchy costs on a robot's computer,
// batch 1, one core, torch-free, as a robot driver would run it:
// - the high level at 10 hz: the depth frame's preprocessing (clip, normalise, area-resize from the
//   camera's 180 x 320) and the student's forward pass (cnn, gru, backbone), through the `hipan`
//   navigator's act, the code path of the benchmark harness. target <= 10 ms.
// - the low level at 50 hz: the shipped low-level student's forward pass alone (target <= 0.5 ms),
//   and the whole controller step (history ring, student, motion estimator, gait prior, clamp).
// before a student ships (models/highlevel/student.safetensors), an untrained student of the shipped
// config's shape (configs/train/navigation-student.yaml over the shipped teacher) is timed: the time
// of a forward pass does not depend on the weights' values. beside it, an untrained student over
// the camera's whole image: the paper's input, which ours area-resizes to 45 x 80.
#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "hipan/core/files.h"
#include "hipan/core/parallel.h"
#include "hipan/core/rng.h"
#include "hipan/deploy/low_level_controller.h"
#include "hipan/tier/physics_tier.h"
#include "hipan/nav/hipan_student.h"
#include "hipan/rl/nav_student.h"
#include "hipan/rl/safetensors.h"
#include "hipan/sense/sense_config.h"
#include "hipan/tasks/navigation.h"
#include "hipan/world/family.h"
#include "workloads.h"

namespace hipan::bench {

namespace {

// the shipped student, or an untrained one of its shape written to `scratch`; with `full`, an
// untrained one over the camera's whole image (camera_h x camera_w)
std::pair<std::shared_ptr<const PolicyFile>, std::string> onboard_student(const std::filesystem::path& scratch,
                                                                           bool full, int camera_h, int camera_w) {
  const std::filesystem::path shipped = default_student_policy();
  if (!full && std::filesystem::exists(shipped)) return {load_student_policy(shipped), shipped.string()};
  const ConfigReader reader = ConfigReader::load(config_dir() / "train" / "navigation-student.yaml");
  const NavStudentTrainConfig c = NavStudentTrainConfig::from_config(reader);
  const PolicyFile teacher = PolicyFile::load(c.teacher);
  const NavigationConfig env = NavigationConfig::from_config(reader.child("env"));
  const int h = full ? camera_h : env.student.depth_height, w = full ? camera_w : env.student.depth_width;
  const ObsLayout layout = navigation_student_layout(h, w);
  torch::Generator gen = at::make_generator<at::CPUGeneratorImpl>(1);
  const NavStudent s = initial_nav_student(teacher, h, w, layout.size() - h * w, kNumCommands, c.network, gen);
  const auto [mean, var] = student_normalizer_from_teacher(teacher, layout);
  save_safetensors(nav_student_file(s, layout, mean, var, 1e-2, {{"task", "navigation-student"}}), scratch);
  return {load_student_policy(scratch), fmt::format("untrained, the network of configs/train/navigation-student.yaml "
                                                    "over {} x {}", h, w)};
}

}  // namespace

OnboardWorkload::OnboardWorkload(bool full_resolution)
    : scratch_(std::filesystem::temp_directory_path() / "hipan_bench_onboard.safetensors"),
      sense(SenseConfig::load(config_dir() / "sense.yaml")),
      controller(LowLevelController::load(1, PhysicsTierConfig::defaults().policy.string(),
                                          PhysicsTierConfig::defaults().motion.string())) {
  std::tie(student, student_origin) =
      onboard_student(scratch_, full_resolution, sense.camera.height, sense.camera.width);
  std::filesystem::remove(scratch_);
  // the high level: a depth frame of the camera's size, the proprioception, the goal
  Rng rng(11);
  depth.resize(static_cast<size_t>(sense.camera.width) * sense.camera.height);
  for (float& d : depth) d = static_cast<float>(rng.uniform(0.3, 6.0));
  obs.depth = depth.data();
  obs.camera = &sense.camera;
  obs.proprioception = {0.3f, 0.0f, 0.1f, 0.3f, 0.0f, 0.0f, 0, 0, 0, 0.3f, 0};
  obs.angular_velocity = {0.01f, -0.02f, 0.1f};
  obs.motion_estimate = {0.3f, 0.0f, 0.0f, 0.3f, 0.0f};
  obs.goal_body = Vec3(4.0, 1.0, 0.0);
  navigator = std::make_unique<HipanStudentNavigator>(student);
  navigator->reset({});
  // the low level: the shipped student and its motion estimator, at rest with a walking command
  o_p.resize(proprioception_layout().size());
  for (float& v : o_p) v = static_cast<float>(rng.normal(0.0, 0.1));
  offsets.resize(kNumJoints);
  controller.reset(0, 0.0, o_p.data());
  student_obs.resize(controller.policy()->obs_dim());
  controller.student_obs(0, cmd, student_obs.data());
}

OnboardWorkload::~OnboardWorkload() = default;

void OnboardWorkload::high_step() { navigator->act(obs); }
void OnboardWorkload::low_forward() { controller.policy()->act(student_obs); }
void OnboardWorkload::low_step() { controller.act(0, o_p.data(), cmd, offsets.data()); }

nlohmann::json bench_onboard(int repeats) {
  const ThreadLimit one(1);
  torch::set_num_threads(1);
  OnboardWorkload w;
  constexpr int kCalls = 50;  // calls per timed run: the median run over kCalls gives the per-call figure
  const auto per_call = [&](void (OnboardWorkload::*fn)()) {
    return median_seconds([&] {
      for (int k = 0; k < kCalls; ++k) (w.*fn)();
    }, repeats) / kCalls;
  };
  const double high = per_call(&OnboardWorkload::high_step);
  const double low_forward = per_call(&OnboardWorkload::low_forward);
  const double low_step = per_call(&OnboardWorkload::low_step);
  const auto [h, wd] = w.student->depth_shape();
  // the paper's input: the cnn over the whole 180 x 320 image (our student reads 45 x 80)
  OnboardWorkload full(true);
  const double high_full = median_seconds([&] {
    for (int k = 0; k < kCalls; ++k) full.high_step();
  }, repeats) / kCalls;
  return {{"benchmark", "onboard"},
          {"threads", 1},
          {"batch", 1},
          {"student", w.student_origin},
          {"camera", {w.sense.camera.height, w.sense.camera.width}},
          {"student_input", {h, wd}},
          {"high_level_step_ms", 1e3 * high},
          {"target_high_level_step_ms", 10.0},
          {"high_level_step_full_resolution_ms", 1e3 * high_full},
          {"low_level_forward_ms", 1e3 * low_forward},
          {"target_low_level_forward_ms", 0.5},
          {"low_level_controller_step_ms", 1e3 * low_step},
          {"low_level_history", w.controller.history()},
          // one second of the hierarchy, 10 high-level and 50 low-level steps, as a share of one core
          {"core_share_at_10_50_hz", 10 * high + 50 * low_step}};
}

}  // namespace hipan::bench
