// a virtual range scan from the depth image (the classical baselines'
// perception): per beam (a band of image columns), the nearest point that is
// an obstacle to the nominal body, i.e. higher above the feet than a walkable
// step and lower than the body's top. each pixel is placed through the body's
// measured height, roll and pitch (a robot's state estimate and imu), so a
// trunk that pitches while it walks does not see the floor rise into a wall.
// points are kept for a few seconds in the odometry frame, so walls that
// leave the camera's 87° view are remembered.
#pragma once

#include <deque>
#include <vector>

#include "hipan/core/math.h"
#include "hipan/sense/camera.h"

namespace hipan {

struct RangeScanConfig {
  int beams{40};             // column bands over the image width
  double min_height{0.12};   // m above the feet: lower points are walkable ground or steps
  double max_height{0.42};   // m above the feet: higher points pass over the nominal body
  double max_range{3.0};     // m
  double memory_s{4.0};      // s points are remembered for
};

/// Where a depth image was taken: the odometry pose and the body's attitude.
struct ScanPose {
  double x{0}, y{0}, yaw{0};  // odometry frame
  double height{0.30};        // m, the base above the feet
  double roll{0}, pitch{0};   // rad, the body's (XYZ Euler, as BasePose)
};

/// One obstacle point, in the odometry frame.
struct ScanPoint {
  double x{0}, y{0};
  double time{0};
};

class RangeScan {
 public:
  explicit RangeScan(const RangeScanConfig& config = {}) : config_(config) {}
  void clear() { points_.clear(); }
  /// Adds the obstacle points of one depth image taken at `pose`.
  void add(const float* depth, const CameraConfig& camera, const ScanPose& pose, double time);
  /// The nearest remembered point within bearings [b0, b1] (rad, body frame, left +) of the pose;
  /// max_range when none.
  double nearest(double x, double y, double yaw, double b0, double b1) const;
  const std::deque<ScanPoint>& points() const { return points_; }
  const RangeScanConfig& config() const { return config_; }

 private:
  RangeScanConfig config_;
  std::deque<ScanPoint> points_;
};

}  // namespace hipan
