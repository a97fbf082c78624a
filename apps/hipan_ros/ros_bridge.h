// the ros 1 side of the robot node (issue #48), c++17 (core.h says why): the topics, and the
// messages to and from the plain types of core.h. the node `hipan_ros` and `hipan sim serve` (its
// simulated robot) share these, so both ends of sim-to-sim speak one form:
//   in:  depth sensor_msgs/Image (16UC1 mm or 32FC1 m), sensor_msgs/Imu, nav_msgs/Odometry (pose in
//        its frame, twist in the body frame), sensor_msgs/JointState (by name), the foot forces as
//        std_msgs/Float64MultiArray (4, N: FL, FR, RL, RR), the goal geometry_msgs/PoseStamped;
//   out: the joint command std_msgs/Float64MultiArray [q* (12, legged_gym's order), kp, kd],
//        the high level's command geometry_msgs/Twist (linear.x vx, linear.y vy, angular.z wz; the
//        posture in linear.z the body height h, angular.x the roll), the status std_msgs/String (json).
#pragma once

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64MultiArray.h>
#include <std_msgs/String.h>

#include <array>
#include <string>
#include <vector>

#include "core.h"

namespace hipan::ros_bridge {

/// The topic names, each a private parameter (~NAME_topic) over its default.
struct Topics {
  std::string depth{"camera/depth/image_rect_raw"};  // the realsense driver's
  std::string imu{"imu/data"};
  std::string odometry{"odom"};
  std::string joint_states{"joint_states"};
  std::string foot_forces{"foot_forces"};
  std::string goal{"move_base_simple/goal"};
  std::string joint_command{"joint_command"};
  std::string cmd_vel{"cmd_vel"};
  std::string status{"hipan/status"};
  void read(const ros::NodeHandle& private_node);
};

/// The steady clock the runtime runs on (s).
double steady_now();

ros_core::ImageData image_of(const sensor_msgs::Image& m);
std::array<double, 4> quaternion_of(const geometry_msgs::Quaternion& q);  // w, x, y, z

std_msgs::Float64MultiArray joint_command_msg(const ros_core::MotorCommand& c);
/// The joint command's targets and gains; "" or the reason it is refused (not 14 finite values).
std::string joint_command_of(const std_msgs::Float64MultiArray& m, ros_core::MotorCommand& c);
geometry_msgs::Twist twist_of(const std::array<double, 5>& command);

sensor_msgs::Image image_msg(const std::vector<float>& metres, int width, int height, const std::string& encoding,
                             const ros::Time& stamp);
/// The simulated robot's sensors as its drivers would publish them.
sensor_msgs::Imu imu_msg(const ros_core::SimSensors& s, const ros::Time& stamp);
nav_msgs::Odometry odometry_msg(const ros_core::SimSensors& s, const ros::Time& stamp);
sensor_msgs::JointState joint_state_msg(const ros_core::SimSensors& s, const ros::Time& stamp);
std_msgs::Float64MultiArray foot_forces_msg(const ros_core::SimSensors& s);

}  // namespace hipan::ros_bridge
