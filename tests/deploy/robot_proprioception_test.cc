// issue #48: on a robot the low level's o_p is written from the joints, the foot forces and the imu
// (deploy/robot_proprioception.h); in the simulation mujoco writes it. The two agree on the same
// state: the legs' closed-form kinematics against mujoco's feet, the imu's roll and pitch against
// the trunk's, the contacts against the foot forces.
#include "hipan/deploy/robot_proprioception.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hipan/core/rng.h"
#include "hipan/robot/obs_layout.h"
#include "hipan/sim/sim_batch.h"

namespace hipan {
namespace {

TEST(RobotProprioception, TheLegKinematicsPutTheFeetWhereMujocoDoes) {
  const auto model = SimModel::build(nullptr);
  SimBatch sim(*model, 1, 3);
  const RobotSpec& spec = RobotSpec::go1();
  const ObsLayout& l = proprioception_layout();
  const ObsSlice& feet = l.at("feet_body");
  Rng rng(5, 6);
  double worst = 0;
  for (int trial = 0; trial < 50; ++trial) {
    RobotState st;
    st.position = {0, 0, 0.8};  // in the air: no contact holds the pose
    st.roll = rng.uniform(-0.5, 0.5), st.pitch = rng.uniform(-0.5, 0.5), st.yaw = rng.uniform(-3, 3);
    for (int j = 0; j < kNumJoints; ++j) st.q[j] = rng.uniform(spec.q_min[j], spec.q_max[j]);
    sim.set_state(0, st);
    std::vector<float> sim_op(l.size());
    sim.proprioception(0, sim_op.data());
    const auto ours = feet_in_body(LegGeometry::go1(), st.q);
    for (int k = 0; k < feet.size; ++k) worst = std::max(worst, std::abs(ours[k] - sim_op[feet.offset + k]));
  }
  EXPECT_LT(worst, 1e-5) << "m, the largest difference of a foot coordinate over 50 postures";
  // at q0, by hand: the front feet's x 0.1881 - 0.213 (sin 0.8 + sin(0.8 - 1.5)), the rear's
  // -0.1881 - 0.213 (sin 1.0 + sin(1.0 - 1.5)); the left ones' y, with the hip's 0.1 rad
  const auto q0 = feet_in_body(LegGeometry::go1(), spec.q0);
  EXPECT_NEAR(q0[0], 0.1881 - 0.213 * (std::sin(0.8) + std::sin(-0.7)), 1e-12);
  EXPECT_NEAR(q0[6], -0.1881 - 0.213 * (std::sin(1.0) + std::sin(-0.5)), 1e-12);
  const double z_front = -0.213 * (std::cos(0.8) + std::cos(-0.7));
  EXPECT_NEAR(q0[1], 0.04675 + std::cos(0.1) * 0.08 - std::sin(0.1) * z_front, 1e-12);
  EXPECT_NEAR(q0[2], std::sin(0.1) * 0.08 + std::cos(0.1) * z_front, 1e-12);
  EXPECT_NEAR(q0[4], -q0[1], 1e-12);  // FR mirrors FL
}

TEST(RobotProprioception, TheRobotsOpIsTheSimulationsOnTheSameState) {
  const auto model = SimModel::build(nullptr);
  SimBatch sim(*model, 1, 4);
  const RobotSpec& spec = RobotSpec::go1();
  const ObsLayout& l = proprioception_layout();
  // standing on the floor at q0, tilted a little: every foot loaded
  RobotState st;
  st.position = {0, 0, 0.30};
  st.roll = 0.05, st.pitch = -0.04, st.yaw = 0.7;
  st.q = spec.q0;
  sim.set_state(0, st);
  const std::vector<float> zeros(kNumJoints, 0.0f);
  for (int k = 0; k < 10; ++k) sim.step(zeros);
  std::vector<float> sim_op(l.size()), robot_op(l.size());
  sim.proprioception(0, sim_op.data());
  // what a robot's sensors give: the encoders, the foot forces, the imu
  RobotMeasurement m;
  for (int j = 0; j < kNumJoints; ++j) m.q[j] = sim_op[l.at("q").offset + j], m.qd[j] = sim_op[l.at("qdot").offset + j];
  m.foot_force = sim.foot_forces(0);
  const Vec3 e = sim.euler(0);
  m.roll = e.x(), m.pitch = e.y();
  for (int a = 0; a < 3; ++a) m.angular_velocity[a] = sim_op[l.at("angular_velocity_body").offset + a];
  std::array<double, kNumJoints> previous{};
  for (int j = 0; j < kNumJoints; ++j) previous[j] = sim_op[l.at("previous_action").offset + j];
  write_robot_proprioception(m, previous, robot_op.data());
  // mujoco's feet are those of the state before its last integration (mj_step's order), a 5 ms
  // substep behind the joints at these joint speeds; every other slot is the same number
  const ObsSlice& feet = l.at("feet_body");
  for (int k = 0; k < l.size(); ++k) {
    const bool foot = k >= feet.offset && k < feet.offset + feet.size;
    EXPECT_NEAR(robot_op[k], sim_op[k], foot ? 2e-3 : 1e-6) << "o_p[" << k << "]";
  }
  int contacts = 0;
  for (int f = 0; f < kNumFeet; ++f) contacts += robot_op[l.at("contacts").offset + f] > 0.5f;
  EXPECT_EQ(contacts, 4);
  // the imu's quaternion gives the trunk's roll and pitch
  const Eigen::Quaterniond q = Eigen::AngleAxisd(0.3, Vec3::UnitZ()) * Eigen::AngleAxisd(-0.2, Vec3::UnitY()) *
                 Eigen::AngleAxisd(0.1, Vec3::UnitX());
  const Vec3 rpy = euler_xyz_of_quaternion(q.w(), q.x(), q.y(), q.z());
  EXPECT_NEAR(rpy.x(), 0.1, 1e-9);
  EXPECT_NEAR(rpy.y(), -0.2, 1e-9);
  EXPECT_NEAR(rpy.z(), 0.3, 1e-9);
}

}  // namespace
}  // namespace hipan
