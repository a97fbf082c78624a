// the low-level controller (SPEC §4), torch-free and batched over robots: what
// turns a command c and the robot's proprioception o_p into the joint offsets
// the pd loop tracks. it owns the student's o_p history ring, the gait prior
// and its stride phase, the action clip and scale, the clamp to the joint
// range, and the motion estimator's x̂_m. the locomotion task (training), `eval
// locomotion`, the physics tier and a robot driver all call it.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "hipan/core/config.h"
#include "hipan/core/obs_layout.h"
#include "hipan/robot/obs_layout.h"
#include "hipan/robot/robot_spec.h"
#include "hipan/sim/scripted_gait.h"

namespace hipan {

class PolicyFile;

/// A gait prior (ours, docs/history/training-log.md "v6"): the policy's action is a residual on the open-loop
/// trot steered by the command, Delta q = trot(phase, c) + scale * a, after Iscen et al.'s policies
/// modulating trajectory generators. Each robot's phase starts at random and advances at the
/// trot's frequency; the foot lift rises from 0 (standing still) to full at the planar speed or
/// yaw rate given. The previous action in o_p is the whole Delta q, so the phase is observable.
/// Exported in the policy's metadata ("gait") and applied wherever the policy runs.
struct GaitPrior {
  bool enabled{false};
  TrotGait trot;
  double full_speed{0.2};  // m/s: planar commands at least this fast get the full lift
  double full_yaw{0.4};    // rad/s: likewise for yaw-rate commands
  /// The lift: 0 when disabled or standing still, 1 from full_speed or full_yaw on.
  double gain(const Command& cmd) const;
  /// Delta q of the prior for robot command `cmd` at `phase` (rad, legged_gym order).
  void offsets(double phase, const Command& cmd, double* out) const;
  std::string to_json() const;  // "{}" when disabled
  /// From a policy's "gait" metadata; "" or "{}" is no prior. Throws Error naming `origin`.
  static GaitPrior from_json(const std::string& json, const std::string& origin);
  /// The yaml block `gait` (enabled and the fields above), or, with `from: FILE`, the prior a
  /// policy file was trained with.
  static GaitPrior from_config(const ConfigReader& c);
};

/// How a network's action a (12) becomes the offsets SimBatch::step takes (targets q0 + scale *
/// offsets): clip a, add the gait prior's Delta q / scale, keep the target inside the joint range.
struct ActionMap {
  GaitPrior gait;              // off: the paper's a = Delta q
  double action_clip{10.0};    // |a| bound before the pd targets (legged_gym clips at 100)
  double target_margin{0.1};   // rad: targets stay this far inside the joint range (< 0: no bound)
  double dt{0.02};             // s, one low-level step (the phase's advance)
};

/// The student's observation o = [o_p^H (newest first), c] (SPEC §4): H frames of o_p (57) and the
/// command (5). H = 0 is the teacher's layout, whose state the caller builds.
int student_obs_size(int history);
/// H of a low-level student's layout ("locomotion_student": its history slice's frames); 0 for any other.
int student_history(const ObsLayout& layout);

class LowLevelController {
 public:
  /// A controller for `num_robots` robots. `policy` (may be null: the caller runs the network, as
  /// in training) is a student whose history sets H; `motion` (may be null) is its motion
  /// estimator in x_m's units (motion_estimator.safetensors). `history` is used without a policy.
  LowLevelController(int num_robots, const ActionMap& map, std::shared_ptr<const PolicyFile> policy = nullptr,
                     std::shared_ptr<const PolicyFile> motion = nullptr, int history = 0);
  /// A controller running the exported student `policy_file` (its gait from the metadata), with
  /// the motion estimator beside it when `motion_file` is not empty. Refuses a file that is not a
  /// low-level student (wrong kind or layout) by name.
  static LowLevelController load(int num_robots, const std::string& policy_file, const std::string& motion_file = "");

  int size() const { return static_cast<int>(robots_.size()); }
  int history() const { return history_; }
  const ActionMap& action_map() const { return map_; }
  const std::shared_ptr<const PolicyFile>& policy() const { return policy_; }
  const std::shared_ptr<const PolicyFile>& motion() const { return motion_; }

  /// Starts robot `id`'s episode: the stride at `phase` (rad), the history filled with `o_p` (57)
  /// (as at rest: every frame the first), x̂_m cleared.
  void reset(int id, double phase, const float* o_p);
  /// Pushes the step's o_p (57) into the history ring (newest first).
  void record(int id, const float* o_p);
  /// Writes the student's observation [o_p^H, c] (student_obs_size(H)).
  void student_obs(int id, const Command& cmd, float* out) const;
  /// The offsets (12) for a network's action (12) under `cmd`; advances the stride phase.
  void map_action(int id, const Command& cmd, const float* action, float* offsets);
  /// The whole deployed step: records o_p, runs the student and its motion estimator, maps the
  /// action. Needs the policy. Safe to call for different ids from many threads.
  void act(int id, const float* o_p, const Command& cmd, float* offsets);
  /// One robot of a batch: robot `id` of `controller`.
  struct Slot {
    LowLevelController* controller{nullptr};
    int id{0};
  };
  /// act() for many robots at once (issue #46): the student and the estimator run as one matrix
  /// product over the batch (PolicyFile::act_batch), the same as act() robot by robot up to float
  /// rounding. o_p is (slots x 57), commands one a slot, offsets (slots x 12). The slots'
  /// controllers share one student and one estimator (the same loaded files); a batch that mixes
  /// them is refused.
  static void act_batch(const std::vector<Slot>& slots, const float* o_p, const Command* commands, float* offsets);
  /// x̂_m (5: body vx, vy, vz, height, roll; x_m's units) from the last act(); zeros without a
  /// motion estimator.
  const std::array<float, 5>& motion_estimate(int id) const { return robots_[id].motion; }
  double phase(int id) const { return robots_[id].phase; }

 private:
  struct Robot {
    double phase{0};
    std::vector<float> history;  // H frames of o_p, a ring: frame of age a at (head - a) mod H
    int head{0};
    std::vector<float> obs;      // the student's observation, scratch
    std::array<float, 5> motion{};
  };
  ActionMap map_;
  std::shared_ptr<const PolicyFile> policy_, motion_;
  int history_{0};
  std::vector<Robot> robots_;
};

}  // namespace hipan
