// hipan_sim_serve (`hipan sim serve`): a go1 in mujoco behind a robot's ros topics (issue #48). It
// publishes the simulated robot's depth image, imu, odometry, joint states and foot forces, and
// takes the joint command (pd targets and gains) as a robot's motors would, in real time at the
// physics rate (200 hz). The unchanged `hipan_ros` node drives it: sim-to-sim through the
// interface a robot uses.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core.h"
#include "ros_bridge.h"

namespace hipan {
namespace {

struct ServeArgs {
  ros_core::SimOptions sim;
  std::string encoding{"16UC1"};
  double rate{1.0}, goal_after{0}, duration{0};
};

class SimServer {
 public:
  SimServer(const ServeArgs& a, std::unique_ptr<ros_core::SimCore> sim, ros::NodeHandle& node, ros::NodeHandle& param)
      : args_(a), sim_(std::move(sim)) {
    topics_.read(param);
    depth_ = node.advertise<sensor_msgs::Image>(topics_.depth, 2);
    imu_ = node.advertise<sensor_msgs::Imu>(topics_.imu, 4);
    odometry_ = node.advertise<nav_msgs::Odometry>(topics_.odometry, 4);
    joints_ = node.advertise<sensor_msgs::JointState>(topics_.joint_states, 4);
    feet_ = node.advertise<std_msgs::Float64MultiArray>(topics_.foot_forces, 4);
    goal_ = node.advertise<geometry_msgs::PoseStamped>(topics_.goal, 1, true);
    command_ = node.subscribe(topics_.joint_command, 4, &SimServer::on_command, this);
    timer_ = node.createSteadyTimer(ros::WallDuration(sim_->dt() / a.rate), &SimServer::on_tick, this);
    std::printf("hipan sim serve: %s\n", sim_->describe().c_str());
    std::fflush(stdout);
  }

 private:
  void on_command(const std_msgs::Float64MultiArray::ConstPtr& m) {
    ros_core::MotorCommand c;
    const std::string why = ros_bridge::joint_command_of(*m, c);
    if (!why.empty()) {
      ROS_WARN_THROTTLE(1.0, "hipan sim serve: joint command refused: %s", why.c_str());
      return;
    }
    command_in_ = c;
  }
  void say(const std::string& what) {
    std::printf("hipan sim serve: %s at %.1f s\n", what.c_str(), sim_->time());
    std::fflush(stdout);
  }
  void on_tick(const ros::SteadyTimerEvent&) {
    if (!sim_->step(command_in_)) say("the simulation went unstable; the robot was reset");
    const ros::Time stamp = ros::Time::now();
    const ros_core::SimSensors s = sim_->sense();
    joints_.publish(ros_bridge::joint_state_msg(s, stamp));
    feet_.publish(ros_bridge::foot_forces_msg(s));
    imu_.publish(ros_bridge::imu_msg(s, stamp));
    odometry_.publish(ros_bridge::odometry_msg(s, stamp));
    if (s.depth_due) depth_.publish(ros_bridge::image_msg(*s.depth, s.width, s.height, args_.encoding, stamp));
    const auto g = sim_->goal();
    if (args_.goal_after > 0 && !goal_sent_ && sim_->time() >= args_.goal_after) {
      geometry_msgs::PoseStamped p;
      p.header.stamp = stamp, p.header.frame_id = "odom";
      p.pose.position.x = g[0], p.pose.position.y = g[1], p.pose.orientation.w = 1;
      goal_.publish(p);
      goal_sent_ = true;
      say("the task's goal published");
    }
    if (!reached_ && std::hypot(s.x - g[0], s.y - g[1]) <= sim_->goal_radius()) reached_ = true, say("at the goal");
    if (!fell_ && sim_->fell()) fell_ = true, say("the robot fell");
    if (args_.duration > 0 && sim_->time() >= args_.duration) ros::shutdown();
  }

  ServeArgs args_;
  std::unique_ptr<ros_core::SimCore> sim_;
  ros_bridge::Topics topics_;
  ros::Publisher depth_, imu_, odometry_, joints_, feet_, goal_;
  ros::Subscriber command_;
  ros::SteadyTimer timer_;
  ros_core::MotorCommand command_in_;  // none yet: the motors hold the start (send false)
  bool goal_sent_{false}, reached_{false}, fell_{false};
};

}  // namespace
}  // namespace hipan

int main(int argc, char** argv) {
  ros::init(argc, argv, "hipan_sim_serve");
  hipan::ServeArgs a;
  CLI::App app{"hipan sim serve: a simulated Go1 behind a robot's ROS topics (issue #48)"};
  app.add_option("--family", a.sim.family, "the world family (room, corridor, complex-1, complex-2, train)");
  app.add_option("--world-seed", a.sim.world_seed, "the world's seed (default: the family's benchmark seed)");
  app.add_option("--task", a.sim.task, "the benchmark task to start at (its start; its goal with --goal-after)");
  app.add_option("--per-band", a.sim.per_band, "tasks a band in the task set");
  app.add_option("--dr", a.sim.dr, "the randomisation preset: none, train, test");
  app.add_option("--policy", a.sim.policy, "the high-level student the node runs: its training camera is rendered");
  app.add_option("--depth-hz", a.sim.depth_hz, "camera frames a second (default 30, the RealSense's)")->check(CLI::Range(1.0, 200.0));
  app.add_option("--seed", a.sim.seed, "the robot's randomisation seed");
  app.add_option("--encoding", a.encoding, "the depth image's encoding: 16UC1 (mm, as the RealSense) or 32FC1 (m)")
      ->check(CLI::IsMember({"16UC1", "32FC1"}));
  app.add_option("--rate", a.rate, "the simulation's speed over real time")->check(CLI::Range(0.05, 4.0));
  app.add_option("--goal-after", a.goal_after, "publish the task's goal after this many seconds (0: never)");
  app.add_option("--duration", a.duration, "stop after this many simulated seconds (0: run until stopped)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    // the world and the robot first, so a wrong option is refused before waiting for a master
    auto sim = hipan::ros_core::SimCore::create(a.sim);
    ros::NodeHandle node, param("~");
    hipan::SimServer server(a, std::move(sim), node, param);
    ros::spin();
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "hipan sim serve: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hipan sim serve: %s\n", e.what());
    return 1;
  }
  return 0;
}
