// hipan's high-level teacher pi_H^T as a navigator (SPEC §5): the exported
// policy file (torch-free, its spatial encoder included) over the privileged
// state s = (x_M, o_p^H, x_m, p_g^B). at evaluation it gets the maps and the
// final goal, and no sub-goals. the weights are loaded once and shared
// read-only by every episode's navigator. a teacher trained with the visits
// channel (issue #44) keeps its episode's state count here, as training did.
#pragma once

#include <memory>

#include "hipan/nav/navigator.h"
#include "hipan/rl/policy_file.h"
#include "hipan/sense/visit_counts.h"

namespace hipan {

/// The shipped teacher: models/highlevel/teacher.safetensors.
std::filesystem::path default_teacher_policy();
/// Loads a high-level teacher policy file; refuses one of another kind or layout with the file
/// and what it expected.
std::shared_ptr<const PolicyFile> load_teacher_policy(const std::filesystem::path& file);

class HipanTeacherNavigator : public Navigator {
 public:
  explicit HipanTeacherNavigator(std::shared_ptr<const PolicyFile> policy);
  std::string name() const override { return "hipan-teacher"; }
  NavNeeds needs() const override { return {false, true, true}; }
  void reset(const EpisodeStart& start) override;
  Command act(const NavObservation& obs) override;
  /// The state s the last act() read (tests: training's and evaluation's inputs agree).
  const std::vector<float>& last_input() const { return state_; }

 private:
  std::shared_ptr<const PolicyFile> policy_;
  CommandMap command_map_;  // the action's mapping it trained with
  Command last_{};
  bool first_{true};
  std::vector<float> state_;
  // the visits channel's memory (a policy trained with it, issue #44): this episode's state count
  bool visits_{false};
  double count_cell_{0.5};
  VisitCounts counts_;
  std::vector<float> visits25d_;
};

}  // namespace hipan
