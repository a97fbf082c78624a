// an open-loop trot in joint space, steered by a planar command (vx, vy, wz): the diagonal pairs
// FL+RR and FR+RL in antiphase; each swing lifts the foot by folding the calf and carries it
// along the commanded direction by swinging the thigh (fore-aft) and the hip (sideways); a
// turn strides the right legs further than the left ones. it has no balance and no feedback.
// two uses: `hipan sim trot`, a check that the actuation (pd gains, torque limits, joint
// damping, friction cone) lets the go1 step at all (docs/simulation.md, "Joint damping"), and
// the low-level policy's gait prior (tasks/locomotion.h, GaitPrior).
#pragma once

#include <array>

#include "hipan/robot/robot_spec.h"

namespace hipan {

struct TrotGait {
  double frequency{2.0};  // hz, one stride per period
  double calf{1.1};       // rad: the calf folds this much more at mid-swing (the foot lifts)
  double stride{1.0};     // rad of thigh swing amplitude per m/s of a leg's commanded speed
  double lateral{0.0};    // rad of hip swing amplitude per m/s of commanded vy (0: in place; measured
                          // 0.5 and 1 sway and turn instead of stepping sideways: docs/simulation.md)
  double turn{0.13};      // m: a leg's commanded speed is vx -+ turn * wz (left -, right +)
  double max_swing{0.6};  // rad: bound on each swing amplitude

  /// The joint offsets from q0 (rad, legged_gym order) at stride phase `phase` (rad, FL's; the
  /// others offset from it) for planar command (vx, vy, wz); the calf's fold is scaled by `lift`.
  /// Swing is sin p > 0: the thigh goes from aft to fore (for vx > 0) while the calf folds; in
  /// stance it goes back aft with the foot on the ground.
  void offsets_at_phase(double phase, const std::array<double, 3>& planar, double lift, double* out) const;
  /// The same at time t (phase 2 pi f t, full lift), as policy actions: offsets / scale.
  void actions(double t, const std::array<double, 3>& planar, double scale, float* out) const;
};

}  // namespace hipan
