#include "hipan/nav/runtime_navigator.h"

#include <fmt/format.h>

#include "hipan/core/error.h"

namespace hipan {

RuntimeNavigator::RuntimeNavigator(std::unique_ptr<Navigator> navigator, const CameraConfig& camera)
    : navigator_(std::move(navigator)) {
  require(navigator_ != nullptr, "RuntimeNavigator", "a navigator");
  const NavNeeds needs = navigator_->needs();
  if (needs.local_maps || needs.privileged) {
    throw UsageError(fmt::format("{} reads the privileged maps or pose, which a robot does not have (run the student, "
                                 "`hipan`)",
                                 navigator_->name()));
  }
  camera_ = fitted_camera(camera, needs);
  obs_.proprioception.assign(kPropLastCommand + kNumCommands, 0.0f);
}

void RuntimeNavigator::reset(const Vec3& start, Vec2 goal) {
  EpisodeStart s;
  s.start = start, s.goal = goal;
  navigator_->reset(s);
}

Command RuntimeNavigator::act(const HighLevelFrame& f) {
  // the frames' own size (the navigator resizes them to its input); the optics stay the trained ones
  if (f.depth != nullptr) camera_.width = f.width, camera_.height = f.height;
  const HighLevelInput& in = f.input;
  NavObservation& o = obs_;
  o.time = f.time;
  o.depth = f.depth, o.camera = &camera_;
  // what both tiers hand a navigator, from what the robot knows: x_m_hat for the velocities and the
  // height, the gyro's yaw rate, the imu's roll and pitch, the last command
  std::vector<float>& p = o.proprioception;
  p[kPropVx] = static_cast<float>(in.motion[0]), p[kPropVy] = static_cast<float>(in.motion[1]);
  p[kPropWz] = static_cast<float>(in.state.wz), p[kPropHeight] = static_cast<float>(in.motion[3]);
  p[kPropRoll] = static_cast<float>(in.state.roll), p[kPropPitch] = static_cast<float>(in.state.pitch);
  for (int k = 0; k < kNumCommands; ++k) p[kPropLastCommand + k] = static_cast<float>(in.previous[k]);
  o.angular_velocity = {static_cast<float>(in.state.wx), static_cast<float>(in.state.wy), static_cast<float>(in.state.wz)};
  for (int k = 0; k < 5; ++k) o.motion_estimate[k] = static_cast<float>(in.motion[k]);
  o.goal_body = in.goal_body;
  o.odom_x = f.odom_x, o.odom_y = f.odom_y, o.odom_yaw = f.odom_yaw;
  return navigator_->act(o);
}

}  // namespace hipan
