#include "hipan/nav/hipan_teacher.h"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "hipan/core/error.h"
#include "hipan/robot/obs_layout.h"
#include "hipan/world/family.h"

namespace hipan {

std::filesystem::path default_teacher_policy() {
  return config_dir().parent_path() / "models" / "highlevel" / "teacher.safetensors";
}

std::shared_ptr<const PolicyFile> load_teacher_policy(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) {
    throw UsageError(fmt::format("--policy: {} does not exist (train one with `hipan train --config "
                                 "configs/train/navigation-teacher.yaml`)",
                                 file.string()));
  }
  auto p = std::make_shared<PolicyFile>(PolicyFile::load(file));
  if (p->metadata("task") != "navigation") {
    throw UsageError(fmt::format("{}: not a high-level teacher (task '{}', expected 'navigation')", file.string(),
                                 p->metadata("task")));
  }
  p->require_layout(navigation_teacher_layout());
  if (p->action_dim() != kNumCommands) {
    throw UsageError(fmt::format("{}: the policy gives {} actions, a command has {}", file.string(), p->action_dim(),
                                 kNumCommands));
  }
  return p;
}

HipanTeacherNavigator::HipanTeacherNavigator(std::shared_ptr<const PolicyFile> policy) : policy_(std::move(policy)) {
  require(policy_ != nullptr, "HipanTeacherNavigator", "no policy");
  // the command mapping and the step it was trained at; the tier supplies the rates
  if (!nlohmann::json::accept(policy_->metadata("navigation", "{}"))) {
    throw Error("the teacher's 'navigation' metadata is not json");
  }
  state_.assign(navigation_teacher_layout().size(), 0.0f);
}

void HipanTeacherNavigator::reset(const EpisodeStart&) { first_ = true; }

Command HipanTeacherNavigator::act(const NavObservation& obs) {
  require(obs.map3d && obs.map25d && obs.true_state, "hipan-teacher", "needs the local maps and the true state");
  const ObsLayout& l = navigation_teacher_layout();
  const TierState& s = *obs.true_state;
  // the episode starts at rest: c_{t-1} is a stand in the current posture (as in training)
  if (first_) last_ = {0, 0, 0, s.height, s.roll}, first_ = false;
  float* x = state_.data();
  const ObsSlice& m3 = l.at("map3d");
  const ObsSlice& m25 = l.at("map25d");
  std::copy(obs.map3d, obs.map3d + m3.size, x + m3.offset);
  std::copy(obs.map25d, obs.map25d + m25.size, x + m25.offset);
  // o_p^H from the tier: roll, pitch, the body rates (the body tier: differences over the step)
  const int rp = l.at("roll_pitch").offset, av = l.at("angular_velocity_body").offset;
  x[rp] = static_cast<float>(s.roll), x[rp + 1] = static_cast<float>(s.pitch);
  x[av] = static_cast<float>(s.wx), x[av + 1] = static_cast<float>(s.wy), x[av + 2] = static_cast<float>(s.wz);
  const int pc = l.at("previous_command").offset;
  for (int k = 0; k < kNumCommands; ++k) x[pc + k] = static_cast<float>(last_[k]);
  const int v = l.at("linear_velocity_body").offset;
  x[v] = static_cast<float>(s.vx), x[v + 1] = static_cast<float>(s.vy), x[v + 2] = static_cast<float>(s.vz);
  x[l.at("height").offset] = static_cast<float>(s.height);
  x[l.at("roll").offset] = static_cast<float>(s.roll);
  // the final goal in the body frame; z as in training: the ground under it against the ground here
  const int g = l.at("subgoal_body").offset;
  x[g] = static_cast<float>(obs.goal_body.x()), x[g + 1] = static_cast<float>(obs.goal_body.y());
  x[g + 2] = static_cast<float>(obs.goal_body.z() + s.height);
  const std::vector<float> a = policy_->act(state_);
  bool beyond = false;
  const auto c = command_from_action(a.data(), &beyond);
  std::copy(c.begin(), c.end(), last_.begin());
  return last_;
}

}  // namespace hipan
