#include "hipan/tier/simulated_robot.h"

#include <algorithm>

#include "hipan/core/error.h"

namespace hipan {

SimulatedRobot::SimulatedRobot(const PhysicsWorld& world, const CameraConfig& camera, int depth_every, uint64_t seed)
    : world_(world), renderer_(world.world(), camera), depth_every_(std::max(1, depth_every)), seed_(seed) {
  depth_.resize(static_cast<size_t>(renderer_.pixels()));
  reset(1, 1, 0);
}

void SimulatedRobot::reset(double x, double y, double yaw) {
  sim_ = std::make_unique<SimBatch>(world_.model(), 1, seed_, world_.sim(), world_.dr());
  const double ground = world_.world().ground_height(x, y);
  sim_->set_spawn(0, Vec3(x, y, ground + RobotSpec::go1().nominal_height + 0.04), yaw);
  sim_->reset({0});
  last_ = JointCommand{};
  last_.q = RobotSpec::go1().q0, last_.kp = RobotSpec::go1().kp, last_.kd = RobotSpec::go1().kd;
  ticks_ = 0;
}

bool SimulatedRobot::step(const JointCommand& command) {
  if (command.send) last_ = command;
  ++ticks_;
  return sim_->step_pd(0, last_.q, last_.kp, last_.kd);
}

RobotMeasurement SimulatedRobot::measure() const {
  RobotMeasurement m;
  const mjData* d = sim_->data(0);
  const RobotIndex& ix = sim_->model().index();
  for (int j = 0; j < kNumJoints; ++j) m.q[j] = d->qpos[ix.qpos[j]], m.qd[j] = d->qvel[ix.dof[j]];
  m.foot_force = sim_->foot_forces(0);
  const Vec3 e = sim_->euler(0);
  m.roll = e.x(), m.pitch = e.y();
  for (int a = 0; a < 3; ++a) m.angular_velocity[a] = d->qvel[ix.root_dof + 3 + a];  // body frame
  return m;
}

SimulatedRobot::Odometry SimulatedRobot::odometry() const {
  const mjData* d = sim_->data(0);
  const RobotIndex& ix = sim_->model().index();
  const Vec3 p = sim_->base_position(0), e = sim_->euler(0);
  const Mat3 R = rotation_xyz(e.x(), e.y(), e.z());
  const Vec3 v = R.transpose() * Vec3(d->qvel[ix.root_dof], d->qvel[ix.root_dof + 1], d->qvel[ix.root_dof + 2]);
  return {p.x(), p.y(), p.z(), e.z(), {v.x(), v.y(), v.z()}};
}

const std::vector<float>& SimulatedRobot::render_depth() {
  const Vec3 p = sim_->base_position(0), e = sim_->euler(0);
  BasePose base;
  base.position = p, base.roll = e.x(), base.pitch = e.y(), base.yaw = e.z();
  renderer_.render(camera_pose(renderer_.camera(), base), depth_.data());
  return depth_;
}

void SimulatedRobot::publish(OnboardRuntime& runtime, double now) {
  const RobotMeasurement m = measure();
  runtime.on_joints(m.q, m.qd, m.foot_force, now, now);
  runtime.on_imu(m.roll, m.pitch, m.angular_velocity, now, now);
  const Odometry o = odometry();
  runtime.on_odometry(o.x, o.y, o.yaw, o.velocity_body, now, now);
  if (depth_due()) runtime.on_depth(render_depth(), camera().width, camera().height, now, now);
}

}  // namespace hipan
