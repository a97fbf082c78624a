// a navigator as the on-board runtime's high level (issue #48): the runtime's frame (depth, imu,
// odometry, x_m_hat, the goal in the body frame) written into the NavObservation the evaluation
// hands it, so the navigator that runs on the robot is the benchmark's, unchanged.
#pragma once

#include <memory>

#include "hipan/deploy/runtime.h"
#include "hipan/nav/navigator.h"

namespace hipan {

class RuntimeNavigator : public HighLevelPolicy {
 public:
  /// `camera`: the robot's depth camera (its mount and optics), fitted to what the navigator trained
  /// with (fitted_camera); the frames may come at another size (the navigator resizes them), but a
  /// camera of other optics (field of view, range) sees another image than the one it trained on.
  RuntimeNavigator(std::unique_ptr<Navigator> navigator, const CameraConfig& camera);
  void reset(const Vec3& start, Vec2 goal) override;
  Command act(const HighLevelFrame& frame) override;
  const Navigator& navigator() const { return *navigator_; }

 private:
  std::unique_ptr<Navigator> navigator_;
  CameraConfig camera_;
  NavObservation obs_;
};

}  // namespace hipan
