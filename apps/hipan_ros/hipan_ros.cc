// hipan_ros: HiPAN on a robot (issue #48), a ros 1 node over the on-board runtime (deploy/runtime.h,
// behind core.h): the depth camera, the imu, the odometry, the joint states and the foot forces in;
// the joint command (pd targets and gains, 200 hz), the high level's command (10 hz) and the status
// out. topics, files and the dry run are private parameters (docs/deployment.md); a robot's driver
// bridges the joint topics to its sdk, and `hipan sim serve` stands in for the robot with mujoco.
#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>

#include "core.h"
#include "ros_bridge.h"

namespace hipan {
namespace {

class HipanNode {
 public:
  HipanNode(ros::NodeHandle& node, ros::NodeHandle& param) {
    topics_.read(param);
    ros_core::NodeFiles f;  // an empty file: the shipped one (core.h)
    param.param<std::string>("runtime_config", f.runtime_config, "");
    param.param<std::string>("low_level_policy", f.low_level_policy, "");
    param.param<std::string>("motion_estimator", f.motion_estimator, "");
    param.param<std::string>("high_level_policy", f.high_level_policy, "");
    param.param<std::string>("sense_config", f.sense_config, "");
    param.param<double>("depth_unit", f.depth_unit, f.depth_unit);
    if (param.hasParam("dry_run")) {
      bool dry = false;
      param.getParam("dry_run", dry);
      f.dry_run = dry ? 1 : 0;
    }
    core_ = ros_core::NodeCore::create(f);
    subs_.push_back(node.subscribe(topics_.depth, 2, &HipanNode::on_depth, this));
    subs_.push_back(node.subscribe(topics_.imu, 4, &HipanNode::on_imu, this));
    subs_.push_back(node.subscribe(topics_.odometry, 4, &HipanNode::on_odometry, this));
    subs_.push_back(node.subscribe(topics_.joint_states, 4, &HipanNode::on_joints, this));
    subs_.push_back(node.subscribe(topics_.foot_forces, 4, &HipanNode::on_foot_forces, this));
    subs_.push_back(node.subscribe(topics_.goal, 1, &HipanNode::on_goal, this));
    joint_command_ = node.advertise<std_msgs::Float64MultiArray>(topics_.joint_command, 4);
    cmd_vel_ = node.advertise<geometry_msgs::Twist>(topics_.cmd_vel, 4);
    status_ = node.advertise<std_msgs::String>(topics_.status, 4, true);
    timer_ = node.createSteadyTimer(ros::WallDuration(1.0 / core_->tick_hz()), &HipanNode::on_tick, this);
    ROS_INFO("hipan_ros: %s", core_->describe().c_str());
  }

 private:
  // every refusal is logged with its reason, at most once a second for each kind of input; the
  // runtime stays safe
  void refused(const std::string& why) {
    if (why.empty()) return;
    const std::string kind = why.substr(0, why.find(':'));
    const double now = ros_bridge::steady_now();
    auto [it, fresh] = last_logged_.try_emplace(kind, now);
    if (!fresh && now - it->second < 1.0) return;
    it->second = now;
    ROS_WARN("hipan_ros: refused %s", why.c_str());
  }
  void on_depth(const sensor_msgs::Image::ConstPtr& m) {
    refused(core_->on_depth(ros_bridge::image_of(*m), m->header.stamp.toSec(), ros_bridge::steady_now()));
  }
  void on_imu(const sensor_msgs::Imu::ConstPtr& m) {
    refused(core_->on_imu(ros_bridge::quaternion_of(m->orientation),
                          {m->angular_velocity.x, m->angular_velocity.y, m->angular_velocity.z},
                          m->header.stamp.toSec(), ros_bridge::steady_now()));
  }
  void on_odometry(const nav_msgs::Odometry::ConstPtr& m) {
    const auto& t = m->twist.twist.linear;
    refused(core_->on_odometry(m->pose.pose.position.x, m->pose.pose.position.y,
                               ros_bridge::quaternion_of(m->pose.pose.orientation), {t.x, t.y, t.z},
                               m->header.stamp.toSec(), ros_bridge::steady_now()));
  }
  void on_joints(const sensor_msgs::JointState::ConstPtr& m) {
    refused(core_->on_joints(m->name, m->position, m->velocity, m->header.stamp.toSec(), ros_bridge::steady_now()));
  }
  void on_foot_forces(const std_msgs::Float64MultiArray::ConstPtr& m) { refused(core_->on_foot_forces(m->data)); }
  void on_goal(const geometry_msgs::PoseStamped::ConstPtr& m) {
    const std::string why = core_->set_goal(m->pose.position.x, m->pose.position.y, ros_bridge::steady_now());
    if (why.empty()) {
      ROS_INFO("hipan_ros: goal (%.2f, %.2f)", m->pose.position.x, m->pose.position.y);
    } else {
      ROS_WARN("hipan_ros: refused %s", why.c_str());
    }
    publish_status();
  }
  void publish_status() {
    std_msgs::String s;
    s.data = core_->status_json();
    status_.publish(s);
  }
  void on_tick(const ros::SteadyTimerEvent&) {
    const ros_core::MotorCommand c = core_->tick(ros_bridge::steady_now());
    if (c.send) joint_command_.publish(ros_bridge::joint_command_msg(c));
    if (++ticks_ % core_->high_level_every() != 0) return;
    cmd_vel_.publish(ros_bridge::twist_of(core_->command()));
    // the status on a change of the goal's, and at 1 hz
    const std::string goal = core_->goal_status();
    if (goal != last_goal_ || ticks_ % (10 * core_->high_level_every()) == 0) publish_status();
    if (goal != last_goal_) ROS_INFO("hipan_ros: %s", core_->status_json().c_str());
    last_goal_ = goal;
  }

  ros_bridge::Topics topics_;
  std::unique_ptr<ros_core::NodeCore> core_;
  std::vector<ros::Subscriber> subs_;
  ros::Publisher joint_command_, cmd_vel_, status_;
  ros::SteadyTimer timer_;
  int64_t ticks_{0};
  std::string last_goal_{"idle"};
  std::map<std::string, double> last_logged_;  // by kind of input: when a refusal was last logged
};

}  // namespace
}  // namespace hipan

int main(int argc, char** argv) {
  ros::init(argc, argv, "hipan_ros");
  ros::NodeHandle node, param("~");
  try {
    hipan::HipanNode hipan_node(node, param);
    ros::spin();
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "hipan_ros: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hipan_ros: %s\n", e.what());
    return 1;
  }
  return 0;
}
