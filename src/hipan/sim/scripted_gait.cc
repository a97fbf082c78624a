#include "hipan/sim/scripted_gait.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace hipan {

void TrotGait::offsets(double t, double* out) const {
  constexpr double kPi = 3.14159265358979323846;
  constexpr std::array<double, kNumFeet> kPhase{0.0, kPi, kPi, 0.0};  // FL, FR, RL, RR
  for (int leg = 0; leg < kNumFeet; ++leg) {
    const double p = 2 * kPi * frequency * t + kPhase[leg];
    out[3 * leg + 0] = 0.0;
    out[3 * leg + 1] = thigh * std::cos(p);
    out[3 * leg + 2] = -calf * std::max(0.0, std::sin(p));
  }
}

void TrotGait::actions(double t, double scale, float* out) const {
  std::array<double, kNumJoints> q{};
  offsets(t, q.data());
  for (int j = 0; j < kNumJoints; ++j) out[j] = static_cast<float>(q[j] / scale);
}

}  // namespace hipan
