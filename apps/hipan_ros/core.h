// the robot node's core behind a c++17 wall (issue #48): ros 1's message headers need
// std::allocator<void>::rebind, which c++20 removed, and hipan is c++20. so the ros side
// (hipan_ros.cc, sim_serve.cc, ros_bridge.cc) compiles as c++17 and sees only this header, of
// plain types; core.cc (c++20) holds the on-board runtime and the simulated robot behind it.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace hipan::ros_core {

inline constexpr int kJoints = 12, kFeet = 4;

/// The joints' names in legged_gym's order (robot/robot_spec), as a joint state carries them.
const std::vector<std::string>& joint_names();

/// A refusal's reason; empty when accepted.
using Refusal = std::string;

/// The runtime's files and switches (the node's private parameters); an empty file is the shipped
/// one: configs/deploy/runtime.yaml, models/lowlevel/student.safetensors and its
/// motion_estimator.safetensors, models/highlevel/student.safetensors, configs/sense.yaml.
struct NodeFiles {
  std::string runtime_config, low_level_policy, motion_estimator, high_level_policy, sense_config;
  int dry_run{-1};  // -1: the runtime config's; 0 or 1: this
  double depth_unit{0.001};  // m a 16-bit unit (the realsense's mm)
};

/// What to command the motors with this tick.
struct MotorCommand {
  std::array<double, kJoints> q{};
  double kp{0}, kd{0};
  bool send{false};
};

/// A depth image as sensor_msgs/Image carries it.
struct ImageData {
  std::string encoding;
  uint32_t width{0}, height{0}, step{0};
  bool big_endian{false};
  const uint8_t* data{nullptr};
  size_t size{0};
};

/// hipan's on-board runtime: the shipped (or given) low-level and high-level students, the safety
/// layer, at the runtime config's rates. Usage errors (a missing or wrong file) throw
/// std::invalid_argument, others std::runtime_error, each with its message.
class NodeCore {
 public:
  static std::unique_ptr<NodeCore> create(const NodeFiles& files);
  virtual ~NodeCore() = default;
  virtual Refusal on_depth(const ImageData& image, double stamp, double at) = 0;
  /// The orientation quaternion (w, x, y, z) and the body rates.
  virtual Refusal on_imu(const std::array<double, 4>& orientation, const std::array<double, 3>& rates, double stamp,
                         double at) = 0;
  /// The pose (x, y and the orientation quaternion) in the odometry frame, the body-frame velocity.
  virtual Refusal on_odometry(double x, double y, const std::array<double, 4>& orientation,
                              const std::array<double, 3>& velocity, double stamp, double at) = 0;
  virtual Refusal on_joints(const std::vector<std::string>& names, const std::vector<double>& position,
                            const std::vector<double>& velocity, double stamp, double at) = 0;
  virtual Refusal on_foot_forces(const std::vector<double>& forces) = 0;
  virtual Refusal set_goal(double x, double y, double at) = 0;
  virtual MotorCommand tick(double now) = 0;
  /// The high level's command [vx, vy, wz, h, roll].
  virtual std::array<double, 5> command() const = 0;
  virtual std::string goal_status() const = 0;  // idle, navigating, reached, timed-out, stopped
  virtual std::string status_json() const = 0;
  virtual double tick_hz() const = 0;
  virtual int high_level_every() const = 0;
  virtual std::string describe() const = 0;
};

/// What the simulated robot's drivers report in one tick.
struct SimSensors {
  std::array<double, kJoints> q{}, qd{};
  std::array<double, kFeet> foot_force{};
  std::array<double, 4> orientation{1, 0, 0, 0};  // w, x, y, z
  std::array<double, 3> rates{};                  // body frame
  double x{0}, y{0}, z{0}, yaw{0};
  std::array<double, 3> velocity_body{};
  bool depth_due{false};
  const std::vector<float>* depth{nullptr};  // metres, when due
  int width{0}, height{0};
};

struct SimOptions {
  std::string family{"room"};
  int64_t world_seed{-1};
  int task{0}, per_band{100};
  std::string dr{"none"}, policy;
  double depth_hz{30};  // the realsense streams depth at 30 fps: a frame is at most 33 ms old at a step
  uint64_t seed{0};
};

/// A go1 in mujoco at a benchmark task's start (tier/simulated_robot.h).
class SimCore {
 public:
  static std::unique_ptr<SimCore> create(const SimOptions& options);
  virtual ~SimCore() = default;
  /// One physics step towards the command (a command not sent leaves the last); false: unstable.
  virtual bool step(const MotorCommand& command) = 0;
  virtual SimSensors sense() = 0;
  virtual double dt() const = 0;
  virtual double time() const = 0;
  virtual std::array<double, 2> goal() const = 0;
  virtual double goal_radius() const = 0;
  virtual bool fell() const = 0;
  virtual std::string describe() const = 0;
};

}  // namespace hipan::ros_core
