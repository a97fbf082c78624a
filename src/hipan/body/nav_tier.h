// the dynamics tier a navigator drives (SPEC Departures 2): a 10 hz command in,
// the body's state and what happened out. two implementations: the body tier
// (BodyModel: the low level's measured response, microseconds a step) here,
// and the physics tier (mujoco with the low-level student in the loop,
// eval/physics_tier.h). the evaluation harness and the high-level policies see
// only this interface, so they run on either tier unchanged.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "hipan/body/body_model.h"
#include "hipan/core/rng.h"

namespace hipan {

/// The body's state after a step, in the terms both tiers can give.
struct TierState {
  double x{0}, y{0}, z{0.30}, yaw{0};  // world: base position and heading
  double vx{0}, vy{0}, vz{0};          // achieved linear velocity, body frame
  double wx{0}, wy{0}, wz{0};          // achieved angular velocity, body frame
  double height{0.30};                 // base above the ground under it
  double roll{0}, pitch{0};            // world roll and pitch
};

/// What one high-level step did: a contact of the body (not a foot) with the world during it; a
/// fall (the episode ends as a failure).
struct TierStep {
  bool collided{false};
  bool fell{false};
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

/// The low-level student's motion estimator's measured error (rmse of vx, vy, vz m/s, h m, roll
/// rad): the v7 student's last dagger iteration (models/lowlevel/student-metrics.csv). The body
/// tier, which has no estimator to run, adds noise of this size to x_m (SPEC Departures).
inline constexpr std::array<double, 5> kMotionEstimateError{0.073, 0.065, 0.055, 0.021, 0.022};

/// The high level's proprioception o_p^H (10, high_level_proprioception_layout): roll, pitch,
/// the body's angular velocity (3), the previous command c_{t-1} (5).
void high_level_proprioception(const TierState& s, const Command& previous, float* out);

/// The body tier: BodyModel at 10 hz. Its pitch is the ground's slope under it, its falls the
/// measured hazard of the commanded posture (BodyModel::fell); the roll and pitch rates and the
/// vertical speed are differences over the step.
class BodyTier : public NavTier {
 public:
  BodyTier(const BodyWorld& world, const ResponseModel& response, const BodyConfig& config = {});
  std::string name() const override { return "body"; }
  void reset(double x, double y, double yaw, const Posture& posture, uint64_t seed) override;
  TierStep step(const Command& command) override;
  const TierState& state() const override { return state_; }
  double dt() const override { return body_.config().dt; }
  double ground_at(double x, double y) const override { return body_.ground_at(x, y); }
  /// x_m plus gaussian noise of `motion_noise` per channel, drawn each step from a stream of its
  /// own (the body's stream, and every body-tier result before issue #21, are unchanged).
  std::array<float, 5> motion_estimate() const override { return estimate_; }
  const BodyModel& body() const { return body_; }
  std::array<double, 5> motion_noise = kMotionEstimateError;

 private:
  void sync(bool at_rest);
  BodyModel body_;
  Rng rng_, noise_rng_;
  TierState state_;
  std::array<float, 5> estimate_{};
};

}  // namespace hipan
