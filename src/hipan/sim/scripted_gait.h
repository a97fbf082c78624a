// an open-loop trot in joint space: a check that the actuation (pd gains, torque limits, joint
// damping, friction cone) lets the go1 move its legs at stepping speed (docs/simulation.md,
// "Joint damping"). not a controller: it has no balance and barely moves the trunk.
#pragma once

#include "hipan/robot/robot_spec.h"

namespace hipan {

struct TrotGait {
  double frequency{2.0};  // hz, one stride per period
  double thigh{0.35};     // rad: the thigh swings q0 +- this (aft at lift-off, fore at touch-down)
  double calf{0.6};       // rad: the calf folds this much more at mid-swing (the foot lifts)

  /// The joint offsets from q0 at time t (rad, legged_gym order). Per leg a phase p, the diagonal
  /// pairs FL+RR and FR+RL in antiphase; swing while sin p > 0: the thigh goes from aft to fore
  /// and the calf folds; in stance the thigh goes back aft with the foot on the ground.
  void offsets(double t, double* out) const;
  /// The same as policy actions: offsets / scale (targets q0 + scale * action).
  void actions(double t, double scale, float* out) const;
};

}  // namespace hipan
