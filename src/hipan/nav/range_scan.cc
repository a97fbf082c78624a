#include "hipan/nav/range_scan.h"

#include <algorithm>
#include <cmath>

namespace hipan {

void RangeScan::add(const float* depth, const CameraConfig& cam, const ScanPose& pose, double time) {
  while (!points_.empty() && points_.front().time < time - config_.memory_s) points_.pop_front();
  const int W = cam.width, H = cam.height;
  // the level frame: the body's heading, z up, its origin at the base
  const Mat3 level = rotation_xyz(pose.roll, pose.pitch, 0.0);
  const Mat3 ray_rotation = level * rotation_xyz(0.0, cam.pitch, 0.0);
  const Vec3 origin = level * cam.position;
  const double fx = cam.fx(), fy = cam.fy();
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const int per_beam = std::max(1, W / config_.beams);
  for (int b = 0; b * per_beam < W; ++b) {
    double best = config_.max_range;
    Vec3 best_point = Vec3::Zero();
    for (int u = b * per_beam; u < std::min(W, (b + 1) * per_beam); ++u) {
      // the pixel's ray (1, ry, rz) (pixel_ray) in the level frame, its column's part once
      const Vec3 column = ray_rotation.col(0) - (u + 0.5 - 0.5 * W) / fx * ray_rotation.col(1);
      for (int v = 0; v < H; ++v) {
        const double d = depth[static_cast<size_t>(v) * W + u];
        if (d >= cam.clip - 1e-6) continue;
        // d is the depth along the optical axis: the point is d times the pixel's ray
        const Vec3 p = origin + d * (column - (v + 0.5 - 0.5 * H) / fy * ray_rotation.col(2));
        const double up = pose.height + p.z();
        if (up < config_.min_height || up > config_.max_height) continue;
        // the nearest by its distance ahead of the camera (for a level camera, the depth itself)
        const double ahead = p.x() - origin.x();
        if (ahead < best) best = ahead, best_point = p;
      }
    }
    if (best >= config_.max_range) continue;
    const double fwd = best_point.x(), lat = best_point.y();
    points_.push_back({pose.x + c * fwd - s * lat, pose.y + s * fwd + c * lat, time});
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
