#include "hipan/tier/body_tier.h"

namespace hipan {

BodyTier::BodyTier(const BodyWorld& world, const ResponseModel& response, const BodyConfig& config)
    : body_(world, response, config), motion_noise_(response.motion_estimate_error), rng_(0, 0xb0d7),
      noise_rng_(0, 0x6d6f74) {}

void BodyTier::reset(double x, double y, double yaw, const Posture& posture, uint64_t seed) {
  rng_ = Rng(seed, 0xb0d7);
  noise_rng_ = Rng(seed, 0x6d6f74);
  body_.reset(x, y, yaw, posture);
  sync(true);
}

TierStep BodyTier::step(const Command& command) {
  TierStep out;
  out.collided = body_.step(command, rng_);
  out.fell = body_.fell();
  if (out.fell) out.fall_cause = body_.knocked() ? "knock" : "hazard";
  sync(false);
  return out;
}

void BodyTier::sync(bool at_rest) {
  const BodyState& b = body_.state();
  const double dt = body_.config().dt;
  // the rates over the step: differences of the achieved base height and roll (0 at rest)
  state_.vz = at_rest ? 0.0 : (b.z - state_.z) / dt;
  state_.wx = at_rest ? 0.0 : (b.roll - state_.roll) / dt;
  state_.wy = at_rest ? 0.0 : (b.pitch - state_.pitch) / dt;
  state_.x = b.x, state_.y = b.y, state_.z = b.z, state_.yaw = b.yaw;
  state_.vx = b.vx, state_.vy = b.vy, state_.wz = b.wz;
  state_.height = b.height, state_.roll = b.roll, state_.pitch = b.pitch;
  const std::array<double, 5> x_m = true_motion_state(state_);
  for (int k = 0; k < 5; ++k) estimate_[k] = static_cast<float>(x_m[k] + motion_noise_[k] * noise_rng_.normal());
}

}  // namespace hipan
