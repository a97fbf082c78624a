#include "hipan/robot/robot_shape.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hipan {

RobotShapeConfig RobotShapeConfig::from_config(const ConfigReader& c) {
  RobotShapeConfig s;
  s.half_length = c.get_positive("half_length", s.half_length);
  s.half_width = c.get_positive("half_width", s.half_width);
  s.half_thickness = c.get_positive("half_thickness", s.half_thickness);
  s.nominal_height = c.get_positive("nominal_height", s.nominal_height);
  s.height_limits = c.get_range("height_limits", s.height_limits);
  s.max_roll = c.get_nonnegative("max_roll", s.max_roll);
  s.min_belly = c.get_nonnegative("min_belly", s.min_belly);
  s.margin = c.get_nonnegative("margin", s.margin);
  s.max_step = c.get_nonnegative("max_step", s.max_step);
  return s;
}

RobotShape::RobotShape(const RobotShapeConfig& config) : config_(config) {}

std::array<std::array<double, 2>, 4> RobotShape::section(double roll) const {
  const double c = std::cos(roll), s = std::sin(roll);
  const double w = config_.half_width, t = config_.half_thickness;
  std::array<std::array<double, 2>, 4> out{};
  const double ys[4] = {w, -w, -w, w}, zs[4] = {t, t, -t, -t};
  for (int i = 0; i < 4; ++i) out[i] = {ys[i] * c - zs[i] * s, ys[i] * s + zs[i] * c};
  return out;
}

std::array<double, 2> RobotShape::height_range(double roll) const {
  if (std::abs(roll) > config_.max_roll + 1e-12) return {1.0, 0.0};
  // the lowest trunk corner must stay min_belly above the ground
  const auto sec = section(roll);
  double lowest = 0;
  for (const auto& p : sec) lowest = std::min(lowest, p[1]);
  const double lo = std::max(config_.height_limits[0], config_.min_belly - lowest);
  return {lo, config_.height_limits[1]};
}

bool RobotShape::reachable(const Posture& p) const {
  const auto r = height_range(p.roll);
  return p.height >= r[0] - 1e-12 && p.height <= r[1] + 1e-12;
}

std::array<double, 2> RobotShape::lateral_extent(double roll) const {
  double lo = 1e9, hi = -1e9;
  for (const auto& p : section(roll)) {
    lo = std::min(lo, p[0]);
    hi = std::max(hi, p[0]);
  }
  return {lo, hi};
}

double RobotShape::top_offset(double v, double roll) const { return top_offset(v, section(roll)); }

double RobotShape::top_offset(double v, const Section& sec) {
  double best = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    const auto& a = sec[i];
    const auto& b = sec[(i + 1) % 4];
    const double lo = std::min(a[0], b[0]), hi = std::max(a[0], b[0]);
    if (v < lo - 1e-12 || v > hi + 1e-12) continue;
    const double z = hi - lo < 1e-12 ? std::max(a[1], b[1])
                                     : a[1] + (b[1] - a[1]) * (v - a[0]) / (b[0] - a[0]);
    best = std::max(best, z);
  }
  return best;
}

double RobotShape::max_top_offset(double v0, double v1, double roll) const {
  const auto ext = lateral_extent(roll);
  const double lo = std::max(v0, ext[0]), hi = std::min(v1, ext[1]);
  if (lo > hi) return -std::numeric_limits<double>::infinity();
  // the upper envelope is concave: its maximum over [lo, hi] is at an end or a corner
  double best = std::max(top_offset(lo, roll), top_offset(hi, roll));
  for (const auto& p : section(roll)) {
    if (p[0] >= lo && p[0] <= hi) best = std::max(best, top_offset(p[0], roll));
  }
  return best;
}

double RobotShape::top_height(const Posture& p) const {
  double top = -1e9;
  for (const auto& c : section(p.roll)) top = std::max(top, c[1]);
  return p.height + top;
}

double RobotShape::lowest_top() const {
  double best = 1e9;
  for (double roll = -config_.max_roll; roll <= config_.max_roll + 1e-9; roll += config_.max_roll / 20) {
    const auto r = height_range(roll);
    if (r[0] <= r[1]) {
      // the top's lowest point across the body, at the deepest crouch
      const auto ext = lateral_extent(roll);
      double low = 1e9;
      for (int i = 0; i <= 20; ++i) low = std::min(low, top_offset(ext[0] + (ext[1] - ext[0]) * i / 20.0, roll));
      best = std::min(best, r[0] + low);
    }
  }
  return best;
}

}  // namespace hipan
