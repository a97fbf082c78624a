#include "hipan/sim/scripted_gait.h"

#include <algorithm>
#include <cmath>

#include "hipan/core/math.h"

namespace hipan {

void TrotGait::offsets_at_phase(double phase, const std::array<double, 3>& planar, double lift, double* out) const {
  constexpr std::array<double, kNumFeet> kPhase{0.0, kPi, kPi, 0.0};  // FL, FR, RL, RR
  constexpr std::array<double, kNumFeet> kSide{-1.0, 1.0, -1.0, 1.0};  // left -, right +
  const auto bound = [this](double a) { return std::clamp(a, -max_swing, max_swing); };
  // thigh: + is aft (the foot moves -x); hip: + moves the foot +y. at lift-off (cos p = 1) the
  // foot is behind and beside the hip, opposite the commanded motion
  const double hip = bound(-lateral * planar[1]);
  for (int leg = 0; leg < kNumFeet; ++leg) {
    const double p = phase + kPhase[leg];
    const double thigh = bound(stride * (planar[0] + kSide[leg] * turn * planar[2]));
    out[3 * leg + 0] = hip * std::cos(p);
    out[3 * leg + 1] = thigh * std::cos(p);
    out[3 * leg + 2] = -lift * calf * std::max(0.0, std::sin(p));
  }
}

void TrotGait::actions(double t, const std::array<double, 3>& planar, double scale, float* out) const {
  std::array<double, kNumJoints> q{};
  offsets_at_phase(2 * kPi * frequency * t, planar, 1.0, q.data());
  for (int j = 0; j < kNumJoints; ++j) out[j] = static_cast<float>(q[j] / scale);
}

}  // namespace hipan
