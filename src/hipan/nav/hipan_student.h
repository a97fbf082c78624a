// hipan's high-level student pi_H^S as a navigator (SPEC §5, paper Sec. IV-B):
// the exported recurrent policy over o = (o_D, o_p^H, x_m_hat, p_g^B): the
// depth image (clipped, normalised and resized to the policy's input as in
// training), the imu's roll, pitch and rates with the previous command, the
// tier's motion estimate and the final goal in the body frame. no maps, no
// sub-goals: what runs on a robot. its gru memory is per episode, cleared by
// reset. the weights are loaded once and shared read-only by every episode.
#pragma once

#include <memory>

#include "hipan/nav/navigator.h"
#include "hipan/rl/policy_file.h"
#include "hipan/sense/preprocess.h"

namespace hipan {

/// The shipped student: models/highlevel/student.safetensors.
std::filesystem::path default_student_policy();
/// Loads a high-level student policy file; refuses another kind (a teacher's among them) with the
/// file and what it expected.
std::shared_ptr<const PolicyFile> load_student_policy(const std::filesystem::path& file);

class HipanStudentNavigator : public Navigator {
 public:
  explicit HipanStudentNavigator(std::shared_ptr<const PolicyFile> policy);
  std::string name() const override { return "hipan"; }
  /// The depth image, rendered by the camera the policy was trained on (its "depth" metadata).
  NavNeeds needs() const override { return needs_; }
  void reset(const EpisodeStart& start) override;
  Command act(const NavObservation& obs) override;
  /// The observation o the last act() read (tests: training's and evaluation's inputs agree).
  const std::vector<float>& last_input() const { return state_; }
  /// The gru's memory (for tests: cleared by reset).
  const std::vector<float>& memory() const { return memory_; }

 private:
  std::shared_ptr<const PolicyFile> policy_;
  PreprocessConfig preprocess_;
  HighLevelSlices slices_;
  NavNeeds needs_;
  CommandMap command_map_;  // the action's mapping it trained with
  Command last_{};
  bool first_{true};
  std::vector<float> state_, memory_, image_;
};

}  // namespace hipan
