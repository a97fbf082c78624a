// the depth camera: a d435i-like pinhole on the go1's trunk (SPEC §5).
// camera frame: x forward (the optical axis), y left, z up. pixel (u, v):
// u = column from the left, v = row from the top; the ray of pixel (u, v) is
// [1, -(u + 0.5 - W/2) / fx, -(v + 0.5 - H/2) / fy], so a ray's parameter is
// its z-depth (distance along the optical axis), as a realsense reports.
#pragma once

#include <string>

#include "hipan/core/config.h"
#include "hipan/core/math.h"

namespace hipan {

struct CameraConfig {
  int width{320};                 // px (SPEC §5: 180 x 320)
  int height{180};                // px
  double hfov_deg{87.0};          // d435i depth field of view (reference/unitree-go1.md)
  double vfov_deg{58.0};
  Vec3 position{0.25, 0.0, 0.12};  // m, in the body frame (SPEC §5, paper §IV-D)
  double pitch{0.0};               // rad, zero tilt (paper §IV-D)
  double clip{4.0};                // m; depth is clipped here, then normalised (paper §IV-D)
  double near{0.01};               // m; geometry closer than this is not seen

  double fx() const;
  double fy() const;
  static CameraConfig from_config(const ConfigReader& c);
};

/// A base (trunk) pose in the world: position and XYZ Euler angles.
struct BasePose {
  Vec3 position{Vec3::Zero()};
  double roll{0}, pitch{0}, yaw{0};
};

/// Parses "x,y,z,roll,pitch,yaw"; throws UsageError naming `option`.
BasePose parse_base_pose(const std::string& text, const std::string& option);

/// Where the camera is: its centre and orientation (world from camera), given
/// the base pose and an extra offset of the mount (augmentation), in the body frame.
struct CameraPose {
  Vec3 origin{Vec3::Zero()};
  Mat3 rotation{Mat3::Identity()};  // columns: camera x, y, z in the world
};

CameraPose camera_pose(const CameraConfig& camera, const BasePose& base,
                       const Vec3& mount_offset = Vec3::Zero(), double pitch_offset = 0.0);

/// The ray of pixel (u, v) in the camera frame (x component 1).
Vec3 pixel_ray(const CameraConfig& camera, int u, int v);

}  // namespace hipan
