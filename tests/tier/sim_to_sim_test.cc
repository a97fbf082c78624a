// issue #48, sim-to-sim without ROS: the on-board runtime (the shipped low-level student at 50 hz,
// the high-level student at 10 hz, the safety layer at 200 hz) drives a go1 in mujoco through the
// inputs a robot's drivers would give, and brings it to the goal of a Room task that the in-process
// evaluation (the physics tier) also solves; its recorded inputs, replayed into a fresh navigator,
// give the same command stream.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hipan/eval/evaluation.h"
#include "hipan/nav/navigator.h"
#include "hipan/nav/runtime_navigator.h"
#include "hipan/tier/simulated_robot.h"
#include "hipan/world/family.h"

namespace hipan {
namespace {

// the runtime's high level, its every input and command kept (a recording of the run)
struct Recorded : HighLevelPolicy {
  std::unique_ptr<RuntimeNavigator> inner;
  Vec3 start{Vec3::Zero()};
  Vec2 goal{0, 0};
  std::vector<HighLevelFrame> frames;
  std::vector<std::vector<float>> depths;
  std::vector<Command> commands;
  explicit Recorded(std::unique_ptr<RuntimeNavigator> n) : inner(std::move(n)) {}
  void reset(const Vec3& s, Vec2 g) override {
    start = s, goal = g;
    inner->reset(s, g);
  }
  Command act(const HighLevelFrame& f) override {
    frames.push_back(f);
    depths.emplace_back(f.depth, f.depth + static_cast<size_t>(f.width) * f.height);
    commands.push_back(inner->act(f));
    return commands.back();
  }
};

TEST(SimToSim, TheRuntimeBringsTheSimulatedGo1ToARoomGoalTheEvaluationReaches) {
  EvalConfig eval = EvalConfig::load_default();
  eval.tier = "physics";
  auto world = NavWorld::build("room", load_family("room").benchmark_seed, 20, eval.planner());
  world->ensure_physics(eval.physics);
  NavContext context;
  context.camera = eval.camera;
  // the first short task the evaluation's student reaches on the physics tier with two run seeds:
  // the runtime's robot draws its own stream, and one reaching episode can be a lucky one (v3's
  // student, not yet trained with physics, fell in the runtime on the first task seed 0 reached)
  const NavTask* task = nullptr;
  auto evaluated = make_navigator("hipan", context);
  world->ensure_renderer(fitted_camera(eval.camera, evaluated->needs()));
  for (const NavTask& t : world->tasks.tasks) {
    if (t.shortest_path_m > 8) continue;
    if (run_episode(*world, *evaluated, t, 0, eval).success && run_episode(*world, *evaluated, t, 1, eval).success) {
      task = &t;
      break;
    }
  }
  ASSERT_NE(task, nullptr) << "the evaluation reached no short Room task";
  // the same task through the runtime: sensors in, pd targets out, at 200 hz
  RuntimeConfig config = RuntimeConfig::load_default();
  auto navigator = std::make_unique<RuntimeNavigator>(make_navigator("hipan", context), eval.camera);
  const CameraConfig camera = fitted_camera(eval.camera, navigator->navigator().needs());
  auto recorded = std::make_unique<Recorded>(std::move(navigator));
  Recorded& record = *recorded;
  OnboardRuntime runtime(config, world->physics->controller(), std::move(recorded));
  SimulatedRobot robot(*world->physics, camera, config.high_level_every, 7);
  robot.reset(task->start.x(), task->start.y(), task->start.z());
  const double dt = 1.0 / config.tick_hz;
  double now = 0;
  bool goal_set = false;
  const double limit = config.safety.soft_start_s + 1 + eval.time_base + eval.time_per_m * task->shortest_path_m;
  while (now < limit && runtime.status().goal != GoalStatus::kReached) {
    robot.publish(runtime, now);
    // the goal once the soft start is over and the robot stands
    if (!goal_set && now > config.safety.soft_start_s + 0.5) {
      ASSERT_TRUE(runtime.set_goal({task->goal.x(), task->goal.y()}, now).ok) << runtime.status().last_refusal;
      goal_set = true;
    }
    ASSERT_TRUE(robot.step(runtime.tick(now)));
    ASSERT_FALSE(robot.fell()) << "at " << now << " s";
    now += dt;
  }
  const RuntimeStatus& s = runtime.status();
  std::printf("task %d (%.1f m): %s after %.1f s, %lld high-level steps\n", task->id, task->shortest_path_m,
              goal_status_name(s.goal), now, static_cast<long long>(s.high_level_steps));
  const Vec2 start{task->start.x(), task->start.y()}, goal{task->goal.x(), task->goal.y()};
  EXPECT_GT(s.high_level_steps, 10 * (goal - start).norm() / 1.5) << "faster than 1.5 m/s?";
  EXPECT_EQ(s.goal, GoalStatus::kReached) << goal_status_name(s.goal) << ": " << s.reason << " (task " << task->id
                                           << ", " << task->shortest_path_m << " m)";
  EXPECT_EQ(s.safety, SafetyMode::kRun) << s.safety_reason;
  EXPECT_EQ(s.refused_inputs, 0) << s.last_refusal;
  const Vec3 p = robot.position();
  EXPECT_LT(std::hypot(p.x() - task->goal.x(), p.y() - task->goal.y()), config.goal_radius + 0.05);
  // the recorded inputs replayed into a fresh navigator give the same command stream, float for float
  ASSERT_EQ(record.frames.size(), static_cast<size_t>(s.high_level_steps));
  RuntimeNavigator replay(make_navigator("hipan", context), eval.camera);
  replay.reset(record.start, record.goal);
  int differ = 0;
  for (size_t k = 0; k < record.frames.size(); ++k) {
    HighLevelFrame f = record.frames[k];
    f.depth = record.depths[k].data();
    differ += replay.act(f) != record.commands[k];
  }
  EXPECT_EQ(differ, 0) << "of " << record.frames.size() << " commands";
}

}  // namespace
}  // namespace hipan
