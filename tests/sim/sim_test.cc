#include "hipan/sim/sim_batch.h"
#include "hipan/sim/scripted_gait.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <type_traits>

#include "../test_worlds.h"
#include "hipan/core/error.h"
#include "hipan/core/parallel.h"
#include "hipan/robot/obs_layout.h"
#include "hipan/world/family.h"
#include "../test_dirs.h"

namespace hipan {

namespace fs = std::filesystem;

namespace {

// a world of rough-tile bumps (a few centimetres) everywhere
World rough_world() {
  World w = make_flat_world({6, 6});
  for (int iy = 0; iy < w.ground.ny; ++iy) {
    for (int ix = 0; ix < w.ground.nx; ++ix) {
      w.ground.at(ix, iy) = static_cast<float>(0.02 + 0.02 * std::sin(ix * 0.9) * std::cos(iy * 0.7));
    }
  }
  return w;
}

// stands n robots for `seconds` at q0 and returns the settled-height range per robot
std::vector<std::array<double, 3>> stand(SimBatch& sim, double seconds) {
  std::vector<std::array<double, 3>> out(sim.size(), {0, 1e9, -1e9});  // settled, min, max
  const std::vector<float> zeros(sim.size() * kNumJoints, 0.0f);
  const int steps = static_cast<int>(seconds / 0.02);
  for (int s = 0; s < steps; ++s) {
    sim.step(zeros);
    for (int i = 0; i < sim.size(); ++i) {
      EXPECT_FALSE(sim.fell(i)) << "robot " << i << " step " << s;
      if (s == 50) out[i][0] = sim.base_height(i);  // settled after 1 s
      if (s >= 50) {
        out[i][1] = std::min(out[i][1], sim.base_height(i));
        out[i][2] = std::max(out[i][2], sim.base_height(i));
      }
    }
  }
  return out;
}

}  // namespace

TEST(Sim, StandsStillAtQ0OnFlatAndRoughGround) {
  const World rough = rough_world();
  for (const World* w : {static_cast<const World*>(nullptr), &rough}) {
    const auto model = SimModel::build(w);
    SimBatch sim(*model, 2, 1);
    for (int i = 0; i < 2; ++i) {
      const double g = w ? w->ground_height(2.0 + i, 3.0) : 0.0;
      sim.set_spawn(i, {2.0 + i, 3.0, g + 0.32}, 0.3 * i);
    }
    sim.reset({0, 1});
    for (const auto& [settled, lo, hi] : stand(sim, 10.0)) {
      EXPECT_GT(settled, 0.22);
      EXPECT_LT(settled, 0.34);
      EXPECT_LT(settled - lo, 0.02);
      EXPECT_LT(hi - settled, 0.02);
    }
    EXPECT_EQ(sim.instabilities(), 0);
  }
}

TEST(Sim, WithoutTorqueItFallsAndTheTrunkContactIsDetected) {
  const auto model = SimModel::build(nullptr);
  DomainRandomization dr;
  dr.torque_scale = {0.0, 0.0};  // no actuation
  dr.push_interval = 0;
  SimBatch sim(*model, 1, 2, {}, dr);
  sim.set_spawn(0, {0, 0, 0.5}, 0);
  sim.reset({0});
  const std::vector<float> zeros(kNumJoints, 0.0f);
  bool fell = false;
  double lowest = 1;
  for (int s = 0; s < 150 && !fell; ++s) {
    sim.step(zeros);
    fell = sim.fell(0);
    lowest = std::min(lowest, sim.base_height(0));
  }
  EXPECT_TRUE(fell);
  EXPECT_LT(lowest, 0.12);
}

TEST(Sim, ACommandedLowBodyIsNotAFall) {
  const auto model = SimModel::build(nullptr);
  SimBatch sim(*model, 1, 3);
  RobotState s;
  s.position = {0, 0, 0.12};
  s.q = RobotSpec::go1().q0;
  for (int l = 0; l < 4; ++l) s.q[3 * l + 1] = 1.4, s.q[3 * l + 2] = -2.6;  // a deep crouch
  sim.set_posture_command(0, 0.12, 0.0);
  sim.set_state(0, s);
  EXPECT_FALSE(sim.fell(0));
  EXPECT_EQ(sim.fall_cause(0), FallCause::kNone);
  s.roll = 0.9;  // far beyond the commanded roll: a fall
  sim.set_state(0, s);
  EXPECT_TRUE(sim.fell(0));
  EXPECT_EQ(sim.fall_cause(0), FallCause::kRoll);
  sim.set_posture_command(0, 0.2, 0.8);  // the same roll, commanded: fine
  sim.set_state(0, s);
  EXPECT_FALSE(sim.fell(0));
  // a body still upright under a new roll command of 1 rad is on its way, not fallen; one rolled
  // the other way beyond the margin has fallen
  sim.set_posture_command(0, 0.3, 1.0);
  s.roll = 0.0;
  sim.set_state(0, s);
  EXPECT_FALSE(sim.fell(0));
  s.roll = -0.9;
  sim.set_state(0, s);
  EXPECT_TRUE(sim.fell(0));
  s.roll = 1.9;
  sim.set_state(0, s);
  EXPECT_TRUE(sim.fell(0));
}

TEST(Sim, TorqueLimitsHold) {
  const auto model = SimModel::build(nullptr);
  DomainRandomization dr;
  dr.torque_scale = {1.3, 1.3};
  SimBatch sim(*model, 1, 4, {}, dr);
  std::vector<float> big(kNumJoints, 8.0f);
  for (int s = 0; s < 20; ++s) {
    for (auto& a : big) a = -a;
    sim.step(big);
    const auto tau = sim.torques(0);
    for (int j = 0; j < kNumJoints; ++j) {
      EXPECT_LE(std::abs(tau[j]), RobotSpec::go1().torque_limit[j] + 1e-9);
    }
  }
  const auto tau = sim.torques(0);
  int saturated = 0;
  for (int j = 0; j < kNumJoints; ++j) saturated += std::abs(tau[j]) > RobotSpec::go1().torque_limit[j] - 1e-6;
  EXPECT_GT(saturated, 6);
}

TEST(Sim, EveryRandomisedParameterIsApplied) {
  const auto model = SimModel::build(nullptr);
  const DomainRandomization dr =
      DomainRandomization::load(config_dir() / "sim" / "domain_randomization.yaml", "test");
  SimBatch sim(*model, 4, 5, {}, dr);
  const mjModel* base = model->model();
  const RobotIndex& ix = model->index();
  for (int i = 0; i < 4; ++i) {
    const DrawnParameters& p = sim.parameters(i);
    const mjModel* m = sim.robot_model(i);
    EXPECT_GE(p.payload, 0.0);
    EXPECT_LE(p.payload, 5.0);
    EXPECT_NEAR(m->body_mass[ix.trunk_body], base->body_mass[ix.trunk_body] + p.payload, 1e-12);
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(std::abs(p.com_offset[k]), 0.15);
      EXPECT_NEAR(m->body_ipos[3 * ix.trunk_body + k], base->body_ipos[3 * ix.trunk_body + k] + p.com_offset[k], 1e-12);
    }
    for (int g : ix.robot_geoms) EXPECT_EQ(m->geom_friction[3 * g], p.friction);
    const double zeta = m->geom_solref[2 * ix.foot_geom[0] + 1];
    if (p.restitution > 1e-6) {
      // the bounce of a damped spring with this ratio is the drawn restitution
      EXPECT_NEAR(std::exp(-zeta * kPi / std::sqrt(1 - zeta * zeta)), p.restitution, 1e-9);
    }
    for (double s : p.torque_scale) {
      EXPECT_GE(s, 0.8);
      EXPECT_LE(s, 1.3);
    }
  }
  EXPECT_NE(sim.parameters(0).payload, sim.parameters(1).payload);
  // a new episode draws again
  const double before = sim.parameters(0).friction;
  sim.reset({0});
  EXPECT_NE(sim.parameters(0).friction, before);
  // the teacher sees what was drawn
  std::vector<float> xd(domain_parameters_layout().size());
  ASSERT_EQ(xd.size(), 18u);
  sim.domain_parameters(1, xd.data());
  EXPECT_FLOAT_EQ(xd[0], sim.parameters(1).payload);
  EXPECT_FLOAT_EQ(xd[4], sim.parameters(1).friction);
  EXPECT_FLOAT_EQ(xd[17], sim.parameters(1).torque_scale[11]);
}

TEST(Sim, SameSeedSameResultWhateverTheThreadCount) {
  const World rough = rough_world();
  const auto model = SimModel::build(&rough);
  const DomainRandomization dr =
      DomainRandomization::load(config_dir() / "sim" / "domain_randomization.yaml", "train");
  auto run = [&](int threads) {
    const ThreadLimit limit(threads);
    SimBatch sim(*model, 6, 7, {}, dr);
    for (int i = 0; i < 6; ++i) sim.set_spawn(i, {1.0 + 0.8 * i, 3.0, 0.36}, 0.1 * i);
    sim.reset({0, 1, 2, 3, 4, 5});
    Rng rng(1);
    std::vector<float> a(6 * kNumJoints);
    for (int s = 0; s < 40; ++s) {
      for (auto& x : a) x = static_cast<float>(rng.uniform(-0.5, 0.5));
      sim.step(a);
    }
    std::vector<double> q;
    for (int i = 0; i < 6; ++i) {
      const mjData* d = sim.data(i);
      q.insert(q.end(), d->qpos, d->qpos + sim.robot_model(i)->nq);
    }
    return q;
  };
  EXPECT_EQ(run(1), run(2));
}

TEST(Sim, ObservationsFollowTheLayout) {
  ASSERT_EQ(proprioception_layout().size(), 57);
  ASSERT_EQ(motion_state_layout().size(), 5);
  const auto model = SimModel::build(nullptr);
  SimBatch sim(*model, 1, 8);
  const std::vector<float> zeros(kNumJoints, 0.0f);
  for (int s = 0; s < 50; ++s) sim.step(zeros);
  std::vector<float> op(57), xm(5);
  sim.proprioception(0, op.data());
  sim.motion_state(0, xm.data());
  const ObsLayout& l = proprioception_layout();
  // a kp = 20 pd sags under the body weight: the knees bend ~0.25 rad past q0
  for (int j = 0; j < 12; ++j) EXPECT_NEAR(op[l.at("q").offset + j], RobotSpec::go1().q0[j], 0.3);
  for (int f = 0; f < 4; ++f) {
    EXPECT_LT(op[l.at("feet_body").offset + 3 * f + 2], -0.2);  // feet below the trunk
    EXPECT_EQ(op[l.at("contacts").offset + f], 1.0f);
  }
  EXPECT_GT(op[l.at("feet_body").offset + 0], 0.1);   // FL foot ahead
  EXPECT_GT(op[l.at("feet_body").offset + 1], 0.05);  // and to the left
  EXPECT_NEAR(xm[3], sim.base_height(0), 1e-6);
  EXPECT_NEAR(xm[0], 0.0, 0.05);
}

TEST(Sim, ExportedSceneReloadsAndHeightsAgree) {
  const World w = rough_world();
  const auto model = SimModel::build(&w);
  const testing::TempDir dir("scene");
  const fs::path out = dir / "scene.xml";
  model->export_xml(out);
  char err[1000] = "";
  mjModel* reloaded = mj_loadXML(out.c_str(), nullptr, err, sizeof(err));
  ASSERT_NE(reloaded, nullptr) << err;
  EXPECT_EQ(reloaded->ngeom, model->model()->ngeom);
  EXPECT_EQ(reloaded->nhfielddata, model->model()->nhfielddata);
  // the ground mujoco collides with is the world's ground
  mjData* d = mj_makeData(reloaded);
  mj_forward(reloaded, d);
  Rng rng(3);
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    const double x = rng.uniform(0.5, 5.5), y = rng.uniform(0.5, 5.5);
    mjtNum p[3] = {x, y, 2.0}, dir[3] = {0, 0, -1};
    int geom = -1;
    const mjtNum dist = mj_ray(reloaded, d, p, dir, nullptr, 1, mj_name2id(reloaded, mjOBJ_BODY, "trunk"), &geom);
    ASSERT_GT(dist, 0);
    worst = std::max(worst, std::abs((2.0 - dist) - w.ground_height(x, y)));
  }
  EXPECT_LT(worst, 0.003);  // triangles against bilinear patches on bumps of 2 cm
  mj_deleteData(d);
  mj_deleteModel(reloaded);
}

TEST(Sim, BadInputIsRefused) {
  EXPECT_THROW(DomainRandomization::load(config_dir() / "sim" / "domain_randomization.yaml", "moon"), UsageError);
  const auto model = SimModel::build(nullptr);
  SimBatch sim(*model, 2, 9);
  std::vector<float> a(2 * kNumJoints, 0.0f);
  a[14] = NAN;
  try {
    sim.step(a);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("robot 1"), std::string::npos);
  }
  EXPECT_THROW(sim.step(std::vector<float>(5, 0.0f)), Error);
  setenv("HIPAN_ASSET_DIR", "/nonexistent", 1);
  EXPECT_THROW(SimModel::build(nullptr), Error);
  unsetenv("HIPAN_ASSET_DIR");
}

TEST(Sim, PushesKickTheTrunkOnSchedule) {
  const auto model = SimModel::build(nullptr);
  DomainRandomization dr;
  dr.push_interval = 0.1;  // every 5 policy steps
  dr.push_velocity = 1.0;
  SimBatch pushed(*model, 1, 11, {}, dr), calm(*model, 1, 11);
  const std::vector<float> zeros(kNumJoints, 0.0f);
  double pushed_speed = 0, calm_speed = 0;
  for (int s = 0; s < 5; ++s) {
    pushed.step(zeros);
    calm.step(zeros);
  }
  pushed_speed = std::hypot(pushed.data(0)->qvel[0], pushed.data(0)->qvel[1]);
  calm_speed = std::hypot(calm.data(0)->qvel[0], calm.data(0)->qvel[1]);
  EXPECT_GT(pushed_speed, 5 * calm_speed + 0.05);
}

// issue #45: a shove is sideways in the body's frame, whatever way the robot faces
TEST(Sim, ShovesKickTheTrunkSideways) {
  const auto model = SimModel::build(nullptr);
  DomainRandomization dr;
  dr.push_interval = 0;
  dr.shove_interval = 0.1;  // every 5 policy steps
  dr.shove_velocity = 1.0;
  SimBatch shoved(*model, 1, 11, {}, dr);
  const double yaw = 0.7;
  shoved.set_spawn(0, Vec3(1.0, 1.0, RobotSpec::go1().nominal_height + 0.02), yaw);
  shoved.reset({0});
  const std::vector<float> zeros(kNumJoints, 0.0f);
  for (int s = 0; s < 5; ++s) shoved.step(zeros);
  const double vx = shoved.data(0)->qvel[0], vy = shoved.data(0)->qvel[1];
  const double forward = std::cos(yaw) * vx + std::sin(yaw) * vy, sideways = -std::sin(yaw) * vx + std::cos(yaw) * vy;
  EXPECT_GT(std::abs(sideways), 0.3);  // U(0.5, 1.0) m/s, less what the step's contacts took
  EXPECT_LT(std::abs(forward), 0.3 * std::abs(sideways));
}

TEST(Sim, ConfigFileSetsTheSolverAndFallLimits) {
  const SimConfig c = SimConfig::load(config_dir() / "sim" / "sim.yaml");
  EXPECT_EQ(c.solver.cone, "pyramidal");
  EXPECT_EQ(c.solver.iterations, 8);
  EXPECT_DOUBLE_EQ(c.solver.timestep, 0.005);
  EXPECT_EQ(c.decimation, 4);
  EXPECT_DOUBLE_EQ(c.falls.max_pitch, 1.0);
  const auto model = SimModel::build(nullptr, c.solver);
  EXPECT_EQ(model->model()->opt.cone, mjCONE_PYRAMIDAL);
  EXPECT_DOUBLE_EQ(model->model()->opt.impratio, 100.0);
  // the code's defaults are the file's, and the reference keeps the settings v1-v7 trained under
  const SolverConfig d;
  EXPECT_EQ(d.cone, c.solver.cone);
  EXPECT_EQ(d.iterations, c.solver.iterations);
  EXPECT_EQ(d.box_bodies, c.solver.box_bodies);
  EXPECT_EQ(d.collisions, c.solver.collisions);
  EXPECT_EQ(d.hfield_collider, c.solver.hfield_collider);
  const SimConfig r = SimConfig::load(config_dir() / "sim" / "reference.yaml");
  EXPECT_EQ(r.solver.cone, "elliptic");
  EXPECT_EQ(r.solver.iterations, 20);
  EXPECT_FALSE(r.solver.box_bodies);
  EXPECT_EQ(r.solver.hfield_collider, "mujoco");
  // the training physics is sim.yaml's but for the legs against the heightfield (issue #18); in both
  // the trunk's contact with a box is no fall (issue #45: the terrain's obstacle column; issue #46: the
  // benchmark counts it as a collision)
  const SimConfig t = SimConfig::load(config_dir() / "sim" / "training.yaml");
  EXPECT_EQ(c.solver.hfield_collider, "mujoco");
  EXPECT_EQ(t.solver.hfield_collider, "analytic");
  SolverConfig rest = t.solver;
  rest.hfield_collider = c.solver.hfield_collider;
  EXPECT_TRUE(rest == c.solver);
  EXPECT_FALSE(c.falls.trunk_obstacle_contact);
  EXPECT_TRUE(c.falls.trunk_contact);
  EXPECT_TRUE(t.falls == c.falls);
  EXPECT_EQ(t.decimation, c.decimation);
  EXPECT_DOUBLE_EQ(t.max_joint_velocity, c.max_joint_velocity);
}

// collision classes (issue #18): a calf lying on the terrain touches nothing, while the same calf
// against a wall, and a foot on the terrain, do; "all" keeps the compiled filter; with the boxes in
// static bodies of their own the robot is the same, and it stands on rough ground
TEST(Sim, CollisionClassesKeepTheFeetOnTheGroundAndTheLegsOffIt) {
  World w = rough_world();
  w.boxes.push_back(testing::make_box(BoxKind::kWall, 5.0, 3.0, -0.05, 1.0, 0.2, 1.0));
  SolverConfig classes;
  classes.collisions = "classes";
  const auto all = SimModel::build(&w), cls = SimModel::build(&w, classes);
  const mjModel* m = cls->model();
  const RobotIndex& ix = cls->index();
  auto touches = [&](const mjModel* model, int a, int b) {
    return (model->geom_contype[a] & model->geom_conaffinity[b]) || (model->geom_contype[b] & model->geom_conaffinity[a]);
  };
  const int terrain = mj_name2id(m, mjOBJ_GEOM, "terrain"), wall = mj_name2id(m, mjOBJ_GEOM, "wall_0");
  const int calf = mj_name2id(m, mjOBJ_GEOM, "FL_calf"), hip = mj_name2id(m, mjOBJ_GEOM, "FL_hip");
  const int trunk = mj_name2id(m, mjOBJ_GEOM, "trunk");
  ASSERT_GE(terrain, 0);
  ASSERT_GE(wall, 0);
  EXPECT_FALSE(touches(m, calf, terrain));
  EXPECT_FALSE(touches(m, hip, terrain));
  EXPECT_TRUE(touches(m, calf, wall));
  EXPECT_TRUE(touches(m, trunk, terrain));
  for (int f : ix.foot_geom) {
    EXPECT_TRUE(touches(m, f, terrain));
    EXPECT_TRUE(touches(m, f, wall));
  }
  EXPECT_FALSE(touches(m, calf, mj_name2id(m, mjOBJ_GEOM, "FR_calf")));  // no self-collision
  EXPECT_FALSE(touches(m, terrain, wall));
  // under "all" every robot geom meets the terrain, as compiled
  EXPECT_TRUE(touches(all->model(), calf, terrain));
  EXPECT_EQ(all->model()->geom_contype[calf], 1);
  // boxes in static bodies of their own: the same robot geoms, the wall off the world body
  SolverConfig bodies = classes;
  bodies.box_bodies = true;
  const auto boxed = SimModel::build(&w, bodies);
  EXPECT_EQ(boxed->index().robot_geoms, ix.robot_geoms);
  const int boxed_wall = mj_name2id(boxed->model(), mjOBJ_GEOM, "wall_0");
  EXPECT_NE(boxed->model()->geom_bodyid[boxed_wall], 0);
  EXPECT_EQ(boxed->model()->body_dofnum[boxed->model()->geom_bodyid[boxed_wall]], 0);  // static
  EXPECT_TRUE(touches(boxed->model(), calf, boxed_wall));
  SimBatch sim(*boxed, 1, 1);
  sim.set_spawn(0, {2.0, 3.0, w.ground_height(2.0, 3.0) + 0.32}, 0.0);
  sim.reset({0});
  for (const auto& [settled, lo, hi] : stand(sim, 5.0)) {
    EXPECT_GT(settled, 0.22);
    EXPECT_LT(hi - lo, 0.02);
  }
}

// issue #17: the navigation benchmark's collision is the body against an obstacle; the locomotion
// task's (r12) is any non-foot geom against the world, the ground included
TEST(Sim, ObstacleCollisionsLeaveTheGroundOut) {
  World w = rough_world();
  w.boxes.push_back(testing::make_box(BoxKind::kWall, 5.0, 3.0, -0.05, 1.0, 0.2, 1.0));
  const double under = w.ground_height(2.0, 5.0) + 0.32 + 0.058 - 0.02;
  w.boxes.push_back(testing::make_box(BoxKind::kFloating, 2.0, 5.0, under, under + 0.1, 0.3, 0.3));
  const auto model = SimModel::build(&w);
  const RobotIndex& ix = model->index();
  EXPECT_TRUE(ix.is_ground_geom[mj_name2id(model->model(), mjOBJ_GEOM, "terrain")]);
  EXPECT_FALSE(ix.is_ground_geom[mj_name2id(model->model(), mjOBJ_GEOM, "wall_0")]);
  for (int g : ix.robot_geoms) EXPECT_FALSE(ix.is_ground_geom[g]);
  SimBatch sim(*model, 3, 1);
  // robot 0 lies on its side on the ground; robot 1 stands with its nose in the wall (face at x = 4.8)
  RobotState lying, nose;
  lying.position = {2.0, 3.0, w.ground_height(2.0, 3.0) + 0.1};
  lying.roll = 1.5;
  lying.q = nose.q = RobotSpec::go1().q0;
  nose.position = {4.65, 3.0, w.ground_height(4.65, 3.0) + 0.32};
  // robot 2 stands under a floating box whose underside is 2 cm below its trunk's top
  RobotState flank = nose;
  flank.position = {2.0, 5.0, w.ground_height(2.0, 5.0) + 0.32};
  sim.set_state(0, lying);
  sim.set_state(1, nose);
  sim.set_state(2, flank);
  const std::vector<float> zeros(3 * kNumJoints, 0.0f);
  sim.step(zeros);
  EXPECT_TRUE(sim.collided(0));
  EXPECT_FALSE(sim.obstacle_collided(0));
  EXPECT_TRUE(sim.collided(1));
  EXPECT_TRUE(sim.obstacle_collided(1));
  // the wall pushes the nose back (-x), the box pushes the trunk under it down, not sideways; the
  // ground's push on the robot lying on its side is no obstacle's (issue #45: a collision's shove)
  EXPECT_LT(sim.obstacle_shove(1).x(), -0.01);
  EXPECT_LT(std::abs(sim.obstacle_shove(1).y()), std::abs(sim.obstacle_shove(1).x()));
  EXPECT_EQ(sim.obstacle_shove(0).norm(), 0.0);
  // why they fell: the one on its side rolled over; the one under the box has its trunk in it
  // (legged_gym's base contact). (A flank pressed on a wall meets it with the hips and legs, which
  // stand out of the trunk: a trunk contact is a head-on or overhead one.)
  EXPECT_EQ(sim.fall_cause(0), FallCause::kRoll);
  EXPECT_TRUE(sim.obstacle_collided(2));
  EXPECT_EQ(sim.fall_cause(2), FallCause::kTrunkContact);
  EXPECT_STREQ(fall_cause_name(sim.fall_cause(2)), "trunk_contact");
  // issue #45: with the obstacles' trunk contact off (the low level's training among walls), the
  // trunk under the box walks on; the robot on its side still fell
  SimConfig ground_only;
  ground_only.falls.trunk_obstacle_contact = false;
  SimBatch walk_on(*model, 3, 1, ground_only);
  walk_on.set_state(0, lying);
  walk_on.set_state(2, flank);
  walk_on.step(zeros);
  EXPECT_TRUE(walk_on.obstacle_collided(2));
  EXPECT_EQ(walk_on.fall_cause(2), FallCause::kNone);
  EXPECT_EQ(walk_on.fall_cause(0), FallCause::kRoll);
  EXPECT_FALSE(SimConfig::from_config(ConfigReader::parse("falls:\n  trunk_obstacle_contact: false\n", "s.yaml"))
                   .falls.trunk_obstacle_contact);
}

// issue #23: the owners of mujoco's raw models and data cannot be copied (a copy would free twice)
static_assert(!std::is_copy_constructible_v<SimBatch> && !std::is_copy_assignable_v<SimBatch>);
static_assert(!std::is_copy_constructible_v<SimModel> && !std::is_copy_assignable_v<SimModel>);

TEST(Sim, UnstableRobotsAreResetAndCounted) {
  const auto model = SimModel::build(nullptr);
  SimBatch sim(*model, 2, 10);
  RobotState s;
  s.q = RobotSpec::go1().q0;
  s.linear_velocity = {500.0, 0, 0};  // an exploding velocity
  sim.set_state(1, s);
  const std::vector<float> zeros(2 * kNumJoints, 0.0f);
  sim.step(zeros);
  EXPECT_EQ(sim.instabilities(), 1);
  EXPECT_LT(sim.base_position(1).x(), 1.0);  // back at its spawn
  EXPECT_FALSE(sim.fell(0));
  EXPECT_TRUE(sim.fell(1));
  EXPECT_EQ(sim.fall_cause(1), FallCause::kUnstable);
}

// the legs must be fast enough to step: under legged_gym's pd gains a 2 hz trot's thigh swing
// reaches most of its commanded amplitude. menagerie's passive joint damping on top of the pd
// (kd 2.5 in effect) left 27 % and no teacher ever found a gait (docs/simulation.md).
TEST(Sim, LegsFollowATwoHertzTrot) {
  const auto model = SimModel::build(nullptr);
  SimBatch sim(*model, 1, 3);
  sim.reset({0});
  const TrotGait gait{2.0, 0.6};  // calf fold 0.6 rad
  const std::array<double, 3> planar{0.35, 0, 0};  // a thigh swing of +-0.35 rad
  const double scale = RobotSpec::go1().action_scale;
  std::vector<float> a(kNumJoints);
  std::array<double, kNumFeet> lo, hi;
  lo.fill(1e9), hi.fill(-1e9);
  for (int s = 0; s < 150; ++s) {  // 3 s; the swing measured over the last 2
    gait.actions(s * 0.02, planar, scale, a.data());
    sim.step(a);
    ASSERT_FALSE(sim.fell(0)) << "step " << s;
    if (s < 50) continue;
    for (int leg = 0; leg < kNumFeet; ++leg) {
      const double q = sim.data(0)->qpos[model->index().qpos[3 * leg + 1]];
      lo[leg] = std::min(lo[leg], q), hi[leg] = std::max(hi[leg], q);
    }
  }
  for (int leg = 0; leg < kNumFeet; ++leg) EXPECT_GE(hi[leg] - lo[leg], 0.6 * 2 * 0.35) << "leg " << leg;
}

}  // namespace hipan
