#include "hipan/deploy/input_checks.h"

#include <fmt/format.h>

#include <cmath>
#include <cstring>

namespace hipan {

InputCheck depth_to_metres(const DepthImage& image, double depth_unit, std::vector<float>& metres) {
  const bool u16 = image.encoding == "16UC1" || image.encoding == "mono16";
  const bool f32 = image.encoding == "32FC1";
  if (!u16 && !f32) {
    return InputCheck::refuse(fmt::format("depth encoding '{}': expected 16UC1 (mm) or 32FC1 (m)", image.encoding));
  }
  if (image.big_endian) return InputCheck::refuse("depth image is big-endian: expected little-endian");
  if (image.width == 0 || image.height == 0) {
    return InputCheck::refuse(fmt::format("depth image is {} x {}: expected pixels", image.width, image.height));
  }
  const size_t bpp = u16 ? 2 : 4, row = static_cast<size_t>(image.width) * bpp;
  if (image.step < row) {
    return InputCheck::refuse(fmt::format("depth image step {} B: a {} px row of {} needs {} B", image.step,
                                          image.width, image.encoding, row));
  }
  if (image.data.size() < static_cast<size_t>(image.step) * image.height) {
    return InputCheck::refuse(fmt::format("depth image holds {} B: {} rows of {} B need {}", image.data.size(),
                                          image.height, image.step, static_cast<size_t>(image.step) * image.height));
  }
  metres.assign(static_cast<size_t>(image.width) * image.height, 0.0f);
  size_t valid = 0;
  for (uint32_t y = 0; y < image.height; ++y) {
    const char* src = image.data.data() + static_cast<size_t>(y) * image.step;
    for (uint32_t x = 0; x < image.width; ++x) {
      float m = 0;
      if (u16) {
        uint16_t raw = 0;
        std::memcpy(&raw, src + 2 * x, 2);
        m = static_cast<float>(raw * depth_unit);
      } else {
        std::memcpy(&m, src + 4 * x, 4);
        if (!std::isfinite(m) || m < 0) m = 0;
      }
      metres[static_cast<size_t>(y) * image.width + x] = m;
      valid += m > 0;
    }
  }
  if (valid == 0) return InputCheck::refuse("depth image has no valid pixel (all zero or NaN)");
  return {};
}

InputCheck StampOrder::accept(double stamp) {
  if (!std::isfinite(stamp)) return InputCheck::refuse("message stamp is not finite");
  if (any_ && stamp <= last_) {
    return InputCheck::refuse(fmt::format("message stamp {:.3f} s is not after the last one, {:.3f} s: out of order",
                                          stamp, last_));
  }
  any_ = true, last_ = stamp;
  return {};
}

InputCheck check_goal(Vec2 goal, Vec2 robot, double max_distance) {
  if (!std::isfinite(goal.x()) || !std::isfinite(goal.y())) return InputCheck::refuse("goal is not finite");
  const double d = (goal - robot).norm();
  if (d > max_distance) {
    return InputCheck::refuse(fmt::format("goal is unreachable: {:.1f} m away, beyond {:.0f} m", d, max_distance));
  }
  return {};
}

InputCheck joints_from_state(const std::vector<std::string>& names, const std::vector<double>& position,
                             const std::vector<double>& velocity, const RobotSpec& robot,
                             std::array<double, kNumJoints>& q, std::array<double, kNumJoints>& qd) {
  if (names.size() != kNumJoints || position.size() != kNumJoints) {
    return InputCheck::refuse(fmt::format("joint state has {} names and {} positions: expected {} of each",
                                          names.size(), position.size(), kNumJoints));
  }
  if (velocity.size() != kNumJoints) {
    return InputCheck::refuse(fmt::format("joint state has {} velocities: expected {}", velocity.size(), kNumJoints));
  }
  std::array<bool, kNumJoints> seen{};
  for (size_t i = 0; i < names.size(); ++i) {
    int j = 0;
    while (j < kNumJoints && robot.joint_names[j] != names[i]) ++j;
    if (j == kNumJoints) return InputCheck::refuse(fmt::format("joint state names '{}': not a Go1 joint", names[i]));
    if (seen[j]) return InputCheck::refuse(fmt::format("joint state names '{}' twice", names[i]));
    if (!std::isfinite(position[i]) || !std::isfinite(velocity[i])) {
      return InputCheck::refuse(fmt::format("joint state's '{}' is not finite", names[i]));
    }
    seen[j] = true, q[j] = position[i], qd[j] = velocity[i];
  }
  return {};
}

}  // namespace hipan
