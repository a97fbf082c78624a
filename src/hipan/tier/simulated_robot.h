// a go1 in mujoco behind the on-board runtime's inputs (issue #48): what `hipan sim serve` puts
// behind the robot's topics, and what the sim-to-sim tests drive the unchanged runtime with. each
// 200 hz tick it takes the runtime's pd targets and gains as the motors would, steps the physics
// once, and reports what a robot's drivers would: the joint encoders and foot forces, the imu, the
// odometry (the true pose: an ideal odometry source) and, at the camera's rate, the depth image.
#pragma once

#include <memory>
#include <vector>

#include "hipan/deploy/runtime.h"
#include "hipan/sense/camera.h"
#include "hipan/sense/depth_renderer.h"
#include "hipan/tier/physics_tier.h"

namespace hipan {

class SimulatedRobot {
 public:
  /// In `world`'s scene (its randomisation preset's robot), with `camera` on the trunk rendering
  /// every `depth_every` ticks.
  SimulatedRobot(const PhysicsWorld& world, const CameraConfig& camera, int depth_every, uint64_t seed);
  /// Stands the robot at (x, y) facing yaw, its joints at q0, dropped from a few centimetres.
  void reset(double x, double y, double yaw);
  /// One tick: `command`'s targets and gains to the motors (a dry run's leave the last ones), one
  /// physics step. False when the state went unstable (the robot is reset; counted).
  bool step(const JointCommand& command);
  /// This tick's sensors into the runtime, stamped `now` (the depth frame when it is due).
  void publish(OnboardRuntime& runtime, double now);

  /// The joint encoders, the foot forces and the imu.
  RobotMeasurement measure() const;
  /// The odometry: the true pose (an ideal source), the body-frame linear velocity.
  struct Odometry {
    double x{0}, y{0}, z{0}, yaw{0};
    std::array<double, 3> velocity_body{};
  };
  Odometry odometry() const;
  /// Whether this tick is a camera frame's, and the frame (metres, the camera's size).
  bool depth_due() const { return ticks_ % depth_every_ == 0; }
  const std::vector<float>& render_depth();
  const CameraConfig& camera() const { return renderer_.camera(); }
  const SimBatch& sim() const { return *sim_; }
  Vec3 position() const { return sim_->base_position(0); }
  double yaw() const { return sim_->euler(0).z(); }
  bool fell() const { return sim_->fell(0); }
  bool collided() const { return sim_->obstacle_collided(0); }
  int64_t ticks() const { return ticks_; }

 private:
  const PhysicsWorld& world_;
  DepthRenderer renderer_;
  int depth_every_{1};
  uint64_t seed_{0};
  std::unique_ptr<SimBatch> sim_;
  JointCommand last_;
  int64_t ticks_{0};
  std::vector<float> depth_;
};

}  // namespace hipan
