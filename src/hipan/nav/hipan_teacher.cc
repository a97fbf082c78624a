#include "hipan/nav/hipan_teacher.h"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "hipan/core/error.h"
#include "hipan/robot/obs_layout.h"

namespace hipan {

std::filesystem::path default_teacher_policy() {
  return repository_dir() / "models" / "highlevel" / "teacher.safetensors";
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
  const bool visits = p->layout().has("visits25d");
  p->require_layout(navigation_teacher_layout(visits));
  if (p->action_dim() != kNumCommands) {
    throw UsageError(fmt::format("{}: the policy gives {} actions, a command has {}", file.string(), p->action_dim(),
                                 kNumCommands));
  }
  return p;
}

HipanTeacherNavigator::HipanTeacherNavigator(std::shared_ptr<const PolicyFile> policy) : policy_(std::move(policy)) {
  require(policy_ != nullptr, "HipanTeacherNavigator", "no policy");
  visits_ = policy_->layout().has("visits25d");
  state_.assign(navigation_teacher_layout(visits_).size(), 0.0f);
  command_map_ = policy_command_map(*policy_);
  if (visits_) {
    const auto nav = nlohmann::json::parse(policy_->metadata("navigation", "{}"), nullptr, false);
    count_cell_ = nav.is_object() ? nav.value("count_cell", count_cell_) : count_cell_;
    visits25d_.assign(navigation_teacher_visits_layout().at("visits25d").size, 0.0f);
  }
}

void HipanTeacherNavigator::reset(const EpisodeStart& start) {
  first_ = true;
  if (!visits_) return;
  require(start.world_size.x() > 0 && start.world_size.y() > 0, "hipan-teacher",
          "a teacher with the visits channel needs the world's size (EpisodeStart::world_size)");
  counts_ = VisitCounts(start.world_size, count_cell_);
}

Command HipanTeacherNavigator::act(const NavObservation& obs) {
  require(obs.map3d && obs.map25d && obs.true_state, "hipan-teacher", "needs the local maps and the true state");
  const TierState& s = *obs.true_state;
  // the episode starts at rest: c_{t-1} is a stand in the current posture (as in training)
  if (first_) {
    last_ = stand_command(s);
  } else if (visits_) {
    counts_.add(s.x, s.y);  // as training counts: every cell reached after a step, the start not
  }
  first_ = false;
  // s = (x_M, o_p^H, x_m, the final goal): the one writer, as in training (deploy/high_level_obs)
  HighLevelInput in;
  in.state = s;
  in.previous = last_;
  in.goal_body = obs.goal_body;
  in.motion = true_motion_state(s);
  if (visits_) counts_.crop(LocalMapsConfig{}, PlanarPose{s.x, s.y, s.yaw}, visits25d_.data());
  write_teacher_state(in, obs.map3d, obs.map25d, visits_ ? visits25d_.data() : nullptr, state_.data());
  const std::vector<float> a = policy_->act(state_);
  bool beyond = false;
  last_ = command_from_action(a.data(), command_map_, &beyond);
  return last_;
}

}  // namespace hipan
