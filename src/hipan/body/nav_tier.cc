#include "hipan/body/nav_tier.h"

namespace hipan {

void high_level_proprioception(const TierState& s, const Command& previous, float* out) {
  out[0] = static_cast<float>(s.roll), out[1] = static_cast<float>(s.pitch);
  out[2] = static_cast<float>(s.wx), out[3] = static_cast<float>(s.wy), out[4] = static_cast<float>(s.wz);
  for (int k = 0; k < kNumChannels; ++k) out[5 + k] = static_cast<float>(previous[k]);
}

BodyTier::BodyTier(const BodyWorld& world, const ResponseModel& response, const BodyConfig& config)
    : body_(world, response, config), rng_(0, 0xb0d7), noise_rng_(0, 0x6d6f74) {}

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
  const double x_m[5] = {state_.vx, state_.vy, state_.vz, state_.height, state_.roll};
  for (int k = 0; k < 5; ++k) estimate_[k] = static_cast<float>(x_m[k] + motion_noise[k] * noise_rng_.normal());
}

}  // namespace hipan
