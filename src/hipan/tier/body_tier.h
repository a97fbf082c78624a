// the body tier (SPEC Departures 2): BodyModel at 10 hz behind NavTier. its
// pitch is the ground's slope under it, its falls the measured hazard of the
// commanded posture (BodyModel::fell); the roll and pitch rates and the
// vertical speed are differences over the step; x_m_hat is x_m plus the low
// level's measured estimator error (the response file's motion_estimate).
#pragma once

#include <array>

#include "hipan/body/body_model.h"
#include "hipan/core/rng.h"
#include "hipan/tier/nav_tier.h"

namespace hipan {

class BodyTier : public NavTier {
 public:
  BodyTier(const BodyWorld& world, const ResponseModel& response, const BodyConfig& config = {});
  std::string name() const override { return "body"; }
  void reset(double x, double y, double yaw, const Posture& posture, uint64_t seed) override;
  TierStep step(const Command& command) override;
  const TierState& state() const override { return state_; }
  double dt() const override { return body_.config().dt; }
  double ground_at(double x, double y) const override { return body_.ground_at(x, y); }
  /// x_m plus gaussian noise of the response's motion_estimate_error per channel, drawn each step
  /// from a stream of its own.
  std::array<float, 5> motion_estimate() const override { return estimate_; }
  const BodyModel& body() const { return body_; }

 private:
  void sync(bool at_rest);
  BodyModel body_;
  std::array<double, 5> motion_noise_{};
  Rng rng_, noise_rng_;
  TierState state_;
  std::array<float, 5> estimate_{};
};

}  // namespace hipan
