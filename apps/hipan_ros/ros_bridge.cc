#include "ros_bridge.h"

#include <chrono>
#include <cmath>
#include <cstring>

namespace hipan::ros_bridge {

namespace {
geometry_msgs::Quaternion quaternion_msg(const std::array<double, 4>& q) {
  geometry_msgs::Quaternion m;
  m.w = q[0], m.x = q[1], m.y = q[2], m.z = q[3];
  return m;
}
}  // namespace

void Topics::read(const ros::NodeHandle& p) {
  const std::pair<const char*, std::string*> keys[] = {
      {"depth_topic", &depth},           {"imu_topic", &imu},   {"odometry_topic", &odometry},
      {"joint_states_topic", &joint_states}, {"foot_forces_topic", &foot_forces}, {"goal_topic", &goal},
      {"joint_command_topic", &joint_command}, {"cmd_vel_topic", &cmd_vel}, {"status_topic", &status}};
  for (const auto& [key, value] : keys) p.param<std::string>(key, *value, *value);
}

double steady_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

ros_core::ImageData image_of(const sensor_msgs::Image& m) {
  ros_core::ImageData d;
  d.encoding = m.encoding, d.width = m.width, d.height = m.height, d.step = m.step;
  d.big_endian = m.is_bigendian != 0;
  d.data = m.data.data(), d.size = m.data.size();
  return d;
}

std::array<double, 4> quaternion_of(const geometry_msgs::Quaternion& q) { return {q.w, q.x, q.y, q.z}; }

std_msgs::Float64MultiArray joint_command_msg(const ros_core::MotorCommand& c) {
  std_msgs::Float64MultiArray m;
  m.layout.dim.resize(2);
  m.layout.dim[0].label = "q", m.layout.dim[0].size = ros_core::kJoints, m.layout.dim[0].stride = ros_core::kJoints + 2;
  m.layout.dim[1].label = "kp_kd", m.layout.dim[1].size = 2, m.layout.dim[1].stride = 2;
  m.data.assign(c.q.begin(), c.q.end());
  m.data.push_back(c.kp);
  m.data.push_back(c.kd);
  return m;
}

std::string joint_command_of(const std_msgs::Float64MultiArray& m, ros_core::MotorCommand& c) {
  if (m.data.size() != ros_core::kJoints + 2) {
    return std::to_string(m.data.size()) + " values, expected 14 (q* 12, kp, kd)";
  }
  for (double v : m.data) {
    if (!std::isfinite(v)) return "not finite";
  }
  for (int j = 0; j < ros_core::kJoints; ++j) c.q[j] = m.data[j];
  c.kp = m.data[ros_core::kJoints], c.kd = m.data[ros_core::kJoints + 1], c.send = true;
  return {};
}

geometry_msgs::Twist twist_of(const std::array<double, 5>& c) {
  geometry_msgs::Twist t;
  t.linear.x = c[0], t.linear.y = c[1], t.angular.z = c[2];
  t.linear.z = c[3], t.angular.x = c[4];  // the posture: body height h (m) and roll (rad)
  return t;
}

sensor_msgs::Image image_msg(const std::vector<float>& metres, int width, int height, const std::string& encoding,
                             const ros::Time& stamp) {
  sensor_msgs::Image m;
  m.header.stamp = stamp, m.header.frame_id = "camera_depth_optical_frame";
  m.width = width, m.height = height, m.encoding = encoding, m.is_bigendian = 0;
  if (encoding == "16UC1") {
    m.step = 2 * width;
    m.data.resize(static_cast<size_t>(m.step) * height);
    for (size_t i = 0; i < metres.size(); ++i) {
      const double mm = std::isfinite(metres[i]) && metres[i] > 0 ? std::min(65535.0, std::round(metres[i] * 1000.0)) : 0;
      const auto v = static_cast<uint16_t>(mm);
      m.data[2 * i] = static_cast<uint8_t>(v & 0xff), m.data[2 * i + 1] = static_cast<uint8_t>(v >> 8);
    }
  } else {
    m.step = 4 * width;
    m.data.resize(static_cast<size_t>(m.step) * height);
    std::memcpy(m.data.data(), metres.data(), metres.size() * sizeof(float));
  }
  return m;
}

sensor_msgs::Imu imu_msg(const ros_core::SimSensors& s, const ros::Time& stamp) {
  sensor_msgs::Imu m;
  m.header.stamp = stamp, m.header.frame_id = "trunk";
  m.orientation = quaternion_msg(s.orientation);
  m.angular_velocity.x = s.rates[0], m.angular_velocity.y = s.rates[1], m.angular_velocity.z = s.rates[2];
  return m;
}

nav_msgs::Odometry odometry_msg(const ros_core::SimSensors& s, const ros::Time& stamp) {
  nav_msgs::Odometry m;
  m.header.stamp = stamp, m.header.frame_id = "odom", m.child_frame_id = "trunk";
  m.pose.pose.position.x = s.x, m.pose.pose.position.y = s.y, m.pose.pose.position.z = s.z;
  m.pose.pose.orientation = quaternion_msg(s.orientation);
  m.twist.twist.linear.x = s.velocity_body[0], m.twist.twist.linear.y = s.velocity_body[1];
  m.twist.twist.linear.z = s.velocity_body[2];
  return m;
}

sensor_msgs::JointState joint_state_msg(const ros_core::SimSensors& s, const ros::Time& stamp) {
  sensor_msgs::JointState m;
  m.header.stamp = stamp;
  m.name = ros_core::joint_names();
  m.position.assign(s.q.begin(), s.q.end());
  m.velocity.assign(s.qd.begin(), s.qd.end());
  return m;
}

std_msgs::Float64MultiArray foot_forces_msg(const ros_core::SimSensors& s) {
  std_msgs::Float64MultiArray m;
  m.data.assign(s.foot_force.begin(), s.foot_force.end());
  return m;
}

}  // namespace hipan::ros_bridge
