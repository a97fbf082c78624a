#include "hipan/nav/range_scan.h"

#include <algorithm>
#include <cmath>

namespace hipan {

void RangeScan::add(const float* depth, const CameraConfig& cam, double feet_to_camera, double x, double y,
                    double yaw, double time) {
  while (!points_.empty() && points_.front().time < time - config_.memory_s) points_.pop_front();
  const int W = cam.width, H = cam.height;
  const double fx = cam.fx(), fy = cam.fy();
  const double c = std::cos(yaw), s = std::sin(yaw);
  const int per_beam = std::max(1, W / config_.beams);
  for (int b = 0; b * per_beam < W; ++b) {
    double best = config_.max_range, best_lat = 0;
    for (int u = b * per_beam; u < std::min(W, (b + 1) * per_beam); ++u) {
      const double ry = -(u + 0.5 - W / 2.0) / fx;
      for (int v = 0; v < H; ++v) {
        const double d = depth[static_cast<size_t>(v) * W + u];
        if (d >= cam.clip - 1e-6 || d > best) continue;
        // the point in the (level) body frame: forward d, left d ry, up d rz (zero camera tilt)
        const double rz = -(v + 0.5 - H / 2.0) / fy;
        const double up = feet_to_camera + d * rz;
        if (up < config_.min_height || up > config_.max_height) continue;
        best = d, best_lat = d * ry;
      }
    }
    if (best >= config_.max_range) continue;
    const double fwd = best + cam.position.x();  // the camera sits ahead of the base
    const double lat = best_lat + cam.position.y();
    points_.push_back({x + c * fwd - s * lat, y + s * fwd + c * lat, time});
  }
}

double RangeScan::nearest(double x, double y, double yaw, double b0, double b1) const {
  double best = config_.max_range;
  const double c = std::cos(yaw), s = std::sin(yaw);
  for (const ScanPoint& p : points_) {
    const double dx = p.x - x, dy = p.y - y;
    const double fwd = c * dx + s * dy, lat = -s * dx + c * dy;
    const double b = std::atan2(lat, fwd);
    if (b < b0 || b > b1) continue;
    best = std::min(best, std::hypot(fwd, lat));
  }
  return best;
}

}  // namespace hipan
