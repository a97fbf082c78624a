#include "hipan/nav/hipan_student.h"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "hipan/core/error.h"
#include "hipan/robot/obs_layout.h"

namespace hipan {

std::filesystem::path default_student_policy() {
  return repository_dir() / "models" / "highlevel" / "student.safetensors";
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
  slices_ = HighLevelSlices(policy_->layout());
  command_map_ = policy_command_map(*policy_);
  // the camera of its training (NavigationEnv::metadata), so that evaluation renders what it saw
  needs_.depth = true;
  const std::string depth = policy_->metadata("depth", "{}");
  try {
    const nlohmann::json j = nlohmann::json::parse(depth);
    if (j.contains("camera")) {
      const nlohmann::json& c = j["camera"];
      needs_.camera_width = c.at("width").get<int>(), needs_.camera_height = c.at("height").get<int>();
      needs_.hfov_deg = c.at("hfov_deg").get<double>(), needs_.vfov_deg = c.at("vfov_deg").get<double>();
      needs_.clip = c.at("clip").get<double>();
    }
  } catch (const nlohmann::json::exception& e) {
    throw Error(fmt::format("the student's 'depth' metadata is malformed ({})", e.what()));
  }
  memory_.assign(policy_->memory_dim(), 0.0f);
}

void HipanStudentNavigator::reset(const EpisodeStart&) {
  first_ = true;
  std::fill(memory_.begin(), memory_.end(), 0.0f);
}

Command HipanStudentNavigator::act(const NavObservation& obs) {
  require(obs.depth != nullptr && obs.camera != nullptr, "hipan", "needs the depth image and its camera");
  if (obs.proprioception.size() <= kPropPitch) {
    throw Error("hipan: the observation's proprioception has no height, roll and pitch");
  }
  // what the robot knows of itself: the imu's roll, pitch and rates, x_m_hat
  TierState s;
  s.roll = obs.proprioception[kPropRoll], s.pitch = obs.proprioception[kPropPitch];
  s.wx = obs.angular_velocity[0], s.wy = obs.angular_velocity[1], s.wz = obs.angular_velocity[2];
  s.height = obs.proprioception[kPropHeight];
  // the episode starts at rest: c_{t-1} is a stand in the current posture (as in training)
  if (first_) last_ = stand_command(s), first_ = false;
  // the depth image as in training: clipped at the camera's range, normalised, resized
  preprocess_.clip = obs.camera->clip;
  preprocess_depth(preprocess_, obs.depth, obs.camera->width, obs.camera->height, image_);
  // o = (o_D, o_p^H, x_m_hat, the final goal): the one writer, as in training (deploy/high_level_obs)
  HighLevelInput in;
  in.state = s;
  in.previous = last_;
  in.goal_body = obs.goal_body;
  std::copy(obs.motion_estimate.begin(), obs.motion_estimate.end(), in.motion.begin());
  write_student_obs(slices_, in, image_.data(), state_.data());
  const std::vector<float> a = policy_->act(state_, memory_);
  bool beyond = false;
  last_ = command_from_action(a.data(), command_map_, &beyond);
  return last_;
}

}  // namespace hipan
