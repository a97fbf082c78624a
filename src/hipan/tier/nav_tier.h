// the dynamics tier a navigator drives (SPEC Departures 2): a 10 hz command in,
// the body's state and what happened out. two implementations: the body tier
// (tier/body_tier.h: the low level's measured response, microseconds a step)
// and the physics tier (tier/physics_tier.h: mujoco with the low-level student
// in the loop). training (tasks/navigation), the evaluation harness and the
// high-level policies see only this interface, so they run on either tier
// unchanged.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "hipan/deploy/high_level_obs.h"
#include "hipan/robot/obs_layout.h"
#include "hipan/robot/robot_shape.h"

namespace hipan {

/// What one high-level step did: a contact of the body (not a foot) with the world during it; a
/// fall (the episode ends as a failure).
struct TierStep {
  bool collided{false};
  bool fell{false};
  // why it fell (a static name; "" while it stands): the physics tier's FallCause ("low", "roll",
  // "pitch", "trunk_contact", "unstable"), the body tier's "hazard" (its measured fall hazard) or
  // "knock" (its measured chance that a collision ends in a fall)
  const char* fall_cause{""};
  // the planar velocity change the obstacles' contacts gave the body over the step, world frame, m/s
  // (the physics tier's SimBatch::obstacle_shove; the body tier's collisions shove nothing)
  double shove_x{0}, shove_y{0};
  // the mean ||q - q0||^2 of the real joints over the step (the physics tier: SPEC §5's r8 from the
  // joints, issue #46); NaN where the tier has no joints (the body tier: the response's table)
  double joint_deviation_sq{std::numeric_limits<double>::quiet_NaN()};
};

class NavTier {
 public:
  virtual ~NavTier() = default;
  /// "body" or "physics": recorded in every result.
  virtual std::string name() const = 0;
  /// Starts at rest at (x, y, yaw) in `posture`; `seed` is the episode's own stream (noise,
  /// randomisation).
  virtual void reset(double x, double y, double yaw, const Posture& posture, uint64_t seed) = 0;
  /// One high-level step (dt()) under command c.
  virtual TierStep step(const Command& command) = 0;
  virtual const TierState& state() const = 0;
  virtual double dt() const = 0;
  /// The ground height under a point (for the goal's relative height).
  virtual double ground_at(double x, double y) const = 0;
  /// x_m_hat, what the robot estimates of its motion state x_m (vx, vy, vz in the body frame, h,
  /// roll; motion_state_layout): the high-level student's input (SPEC §5).
  virtual std::array<float, 5> motion_estimate() const = 0;
};

/// The tiers: "body", "physics".
const std::vector<std::string>& tier_names();
/// Refuses an unknown tier name with the known ones, naming `field` (a flag or a config key).
void check_tier_name(const std::string& name, const std::string& field);

}  // namespace hipan
