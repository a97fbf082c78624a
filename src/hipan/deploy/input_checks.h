// what the robot node accepts of its inputs (issue #48), ROS-free so that it is tested without a
// master: a depth image as sensor_msgs/Image carries it (16UC1 in mm as the RealSense driver
// publishes, or 32FC1 in m), the order of a topic's stamps, a goal, a joint state by name. Each
// check returns the reason it refuses; the node logs it and keeps (or falls back to) a safe stand.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "hipan/core/math.h"
#include "hipan/robot/robot_spec.h"

namespace hipan {

/// Accepted, or refused with the reason.
struct InputCheck {
  bool ok{true};
  std::string reason;
  static InputCheck refuse(std::string why) { return {false, std::move(why)}; }
};

/// The fields of a sensor_msgs/Image the depth path reads.
struct DepthImage {
  std::string encoding;
  uint32_t width{0}, height{0}, step{0};  // step: bytes a row
  bool big_endian{false};
  std::string data;
};

/// The image in metres (width x height, row-major, 0 where there is no return: 16UC1's 0, 32FC1's
/// NaN, inf or <= 0), `depth_unit` m a 16-bit unit. Refuses another encoding, a big-endian image,
/// an empty or short one, and one with no valid pixel.
InputCheck depth_to_metres(const DepthImage& image, double depth_unit, std::vector<float>& metres);

/// One topic's stamps: each accepted message is newer than the last (a repeat or an older one is
/// refused: out of order).
class StampOrder {
 public:
  InputCheck accept(double stamp);
  double last() const { return last_; }

 private:
  double last_{-1e300};
  bool any_{false};
};

/// A goal in the odometry frame: finite, and within `max_distance` m of the robot (a HiPAN task is
/// at most the benchmark's 30 m; farther is refused as unreachable).
InputCheck check_goal(Vec2 goal, Vec2 robot, double max_distance);

/// A sensor_msgs/JointState's positions and velocities in legged_gym's order (RobotSpec::joint_names),
/// matched by name. Refuses another joint count, an unknown or repeated name, a velocity array of
/// another length, a non-finite value.
InputCheck joints_from_state(const std::vector<std::string>& names, const std::vector<double>& position,
                             const std::vector<double>& velocity, const RobotSpec& robot,
                             std::array<double, kNumJoints>& q, std::array<double, kNumJoints>& qd);

}  // namespace hipan
