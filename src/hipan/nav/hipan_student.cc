#include "hipan/nav/hipan_student.h"

#include <fmt/format.h>

#include <algorithm>

#include "hipan/core/error.h"
#include "hipan/robot/obs_layout.h"
#include "hipan/world/family.h"

namespace hipan {

std::filesystem::path default_student_policy() {
  return config_dir().parent_path() / "models" / "highlevel" / "student.safetensors";
}

std::shared_ptr<const PolicyFile> load_student_policy(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) {
    throw UsageError(fmt::format("--policy: {} does not exist (train one with `hipan train --config "
                                 "configs/train/navigation-student.yaml`)",
                                 file.string()));
  }
  auto p = std::make_shared<PolicyFile>(PolicyFile::load(file));
  const std::string task = p->metadata("task");
  if (task == "navigation") {
    throw UsageError(fmt::format("{}: a high-level teacher (it reads the privileged maps); --method hipan runs the "
                                 "student, --method hipan-teacher the teacher",
                                 file.string()));
  }
  if (task != "navigation-student" || !p->recurrent()) {
    throw UsageError(fmt::format("{}: not a high-level student (task '{}', expected 'navigation-student')",
                                 file.string(), task));
  }
  const auto [h, w] = p->depth_shape();
  p->require_layout(navigation_student_layout(h, w));
  if (p->action_dim() != kNumCommands) {
    throw UsageError(fmt::format("{}: the policy gives {} actions, a command has {}", file.string(), p->action_dim(),
                                 kNumCommands));
  }
  return p;
}

HipanStudentNavigator::HipanStudentNavigator(std::shared_ptr<const PolicyFile> policy) : policy_(std::move(policy)) {
  require(policy_ != nullptr && policy_->recurrent(), "HipanStudentNavigator", "needs a recurrent student policy");
  const auto [h, w] = policy_->depth_shape();
  preprocess_.out_height = h, preprocess_.out_width = w;
  state_.assign(policy_->obs_dim(), 0.0f);
  memory_.assign(policy_->memory_dim(), 0.0f);
}

void HipanStudentNavigator::reset(const EpisodeStart&) {
  first_ = true;
  std::fill(memory_.begin(), memory_.end(), 0.0f);
}

Command HipanStudentNavigator::act(const NavObservation& obs) {
  require(obs.depth != nullptr && obs.camera != nullptr, "hipan", "needs the depth image and its camera");
  const ObsLayout& l = policy_->layout();
  if (obs.proprioception.size() <= kPropPitch) {
    throw Error("hipan: the observation's proprioception has no height, roll and pitch");
  }
  const float height = obs.motion_estimate[3];
  // the episode starts at rest: c_{t-1} is a stand in the current posture (as in training)
  if (first_) last_ = {0, 0, 0, obs.proprioception[kPropHeight], obs.proprioception[kPropRoll]}, first_ = false;
  // the depth image as in training: clipped at the camera's range, normalised, resized
  preprocess_.clip = obs.camera->clip;
  preprocess_depth(preprocess_, obs.depth, obs.camera->width, obs.camera->height, image_);
  float* x = state_.data();
  std::copy(image_.begin(), image_.end(), x + l.at("depth").offset);
  const int rp = l.at("roll_pitch").offset, av = l.at("angular_velocity_body").offset;
  x[rp] = obs.proprioception[kPropRoll], x[rp + 1] = obs.proprioception[kPropPitch];
  std::copy(obs.angular_velocity.begin(), obs.angular_velocity.end(), x + av);
  const int pc = l.at("previous_command").offset;
  for (int k = 0; k < kNumCommands; ++k) x[pc + k] = static_cast<float>(last_[k]);
  // x_m_hat: the tier's estimate (the low level's estimator; the body tier's noisy x_m)
  const int v = l.at("linear_velocity_body").offset;
  std::copy(obs.motion_estimate.begin(), obs.motion_estimate.begin() + 3, x + v);
  x[l.at("height").offset] = height;
  x[l.at("roll").offset] = obs.motion_estimate[4];
  // the final goal in the body frame; z as in training: the ground under it against the ground here
  const int g = l.at("goal_body").offset;
  x[g] = static_cast<float>(obs.goal_body.x()), x[g + 1] = static_cast<float>(obs.goal_body.y());
  x[g + 2] = static_cast<float>(obs.goal_body.z() + height);
  const std::vector<float> a = policy_->act(state_, memory_);
  bool beyond = false;
  const auto c = command_from_action(a.data(), &beyond);
  std::copy(c.begin(), c.end(), last_.begin());
  return last_;
}

}  // namespace hipan
