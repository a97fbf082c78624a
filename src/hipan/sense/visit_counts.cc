#include "hipan/sense/visit_counts.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "hipan/core/error.h"

namespace hipan {

float visit_channel_value(int visits) {
  return visits <= 0 ? 0.0f : static_cast<float>(1.0 - 1.0 / std::sqrt(1.0 + visits));
}

VisitCounts::VisitCounts(Vec2 world_size, double cell) : cell_(cell), size_x_(world_size.x()), size_y_(world_size.y()) {
  require(cell > 0 && world_size.x() > 0 && world_size.y() > 0, "VisitCounts", "a positive cell and world size");
  nx_ = std::max(1, static_cast<int>(std::ceil(size_x_ / cell)));
  ny_ = std::max(1, static_cast<int>(std::ceil(size_y_ / cell)));
  counts_.assign(static_cast<size_t>(nx_) * ny_, 0);
}

int VisitCounts::index(double x, double y) const {
  const int cx = std::clamp(static_cast<int>(x / cell_), 0, nx_ - 1);
  const int cy = std::clamp(static_cast<int>(y / cell_), 0, ny_ - 1);
  return cy * nx_ + cx;
}

int VisitCounts::add(double x, double y) {
  const int c = index(x, y);
  uint16_t& n = counts_[c];
  if (n == 0) touched_.push_back(c);
  if (n < 65535) ++n;
  return n;
}

int VisitCounts::at(double x, double y) const { return counts_[index(x, y)]; }

void VisitCounts::clear() {
  for (int c : touched_) counts_[c] = 0;
  touched_.clear();
}

void VisitCounts::crop(const LocalMapsConfig& c, const PlanarPose& pose, float* out) const {
  const double cs = std::cos(pose.yaw), sn = std::sin(pose.yaw);
  // the channel's value per count, once, for the counts a short episode reaches
  static const std::array<float, 64> value = [] {
    std::array<float, 64> v{};
    for (int k = 0; k < 64; ++k) v[k] = visit_channel_value(k);
    return v;
  }();
  for (int ix = 0; ix < c.map25d_x.n; ++ix) {
    const double lx = c.map25d_x.at(ix);
    for (int iy = 0; iy < c.map25d_y.n; ++iy) {
      const double ly = c.map25d_y.at(iy);
      const double gx = pose.x + cs * lx - sn * ly, gy = pose.y + sn * lx + cs * ly;
      float v = 0.0f;
      if (gx >= 0 && gy >= 0 && gx < size_x_ && gy < size_y_) {
        const int n = counts_[index(gx, gy)];
        v = n < 64 ? value[n] : visit_channel_value(n);
      }
      out[ix * c.map25d_y.n + iy] = v;
    }
  }
}

}  // namespace hipan
