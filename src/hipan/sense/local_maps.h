// privileged local maps around the robot (SPEC §5), robot-centred and
// yaw-aligned, at 0.1 m, with heights relative to the ground under the robot
// (docs/observations.md gives the axes and extents):
//  - M_3D (14 x 11 x 11): occupancy, x forward [-0.4, 0.9] m, y left [-0.5, 0.5] m,
//    z up [0.1, 1.1] m above the ground under the robot (cell centres);
//  - M_2.5D (31 x 21): elevation, x forward [-1.0, 2.0] m, y left [-1.0, 1.0] m;
// and the low-level teacher's height scan (legged_gym style). cells outside
// the world read as occupied.
#pragma once

#include <vector>

#include "hipan/core/config.h"
#include "hipan/world/maps.h"

namespace hipan {

/// A regular grid in the robot's yaw frame: n cells from `start` (a cell centre) by `step`.
struct GridAxis {
  int n{1};
  double start{0};
  double step{0.1};
  double at(int i) const { return start + i * step; }
};

struct LocalMapsConfig {
  // M_3D: (x, y, z) = (14, 11, 11), paper §IV-B
  GridAxis map3d_x{14, -0.4, 0.1}, map3d_y{11, -0.5, 0.1}, map3d_z{11, 0.1, 0.1};
  // M_2.5D: (x, y) = (31, 21), paper §IV-B
  GridAxis map25d_x{31, -1.0, 0.1}, map25d_y{21, -1.0, 0.1};
  double elevation_clip{1.0};  // m; M_2.5D is clipped to [-clip, clip]; outside the world reads +clip
  // the low-level height scan: legged_gym's default grid (17 x 11 points, 0.1 m)
  GridAxis scan_x{17, -0.8, 0.1}, scan_y{11, -0.5, 0.1};

  static LocalMapsConfig from_config(const ConfigReader& c);
  int map3d_size() const { return map3d_x.n * map3d_y.n * map3d_z.n; }
  int map25d_size() const { return map25d_x.n * map25d_y.n; }
  int scan_size() const { return scan_x.n * scan_y.n; }
};

/// A robot's place for the crops: planar position and yaw.
struct PlanarPose {
  double x{0}, y{0}, yaw{0};
};

/// Fills map3d (x-major: [ix][iy][iz], 14 x 11 x 11) with 0/1 and map25d
/// ([ix][iy], 31 x 21) with elevation relative to the ground under the robot.
void crop_local_maps(const WorldMaps& maps, const LocalMapsConfig& config, const PlanarPose& pose,
                     float* map3d, float* map25d);

/// legged_gym-style height scan ([ix][iy]): base_z minus the highest surface
/// under each point (ground or box top); outside the world reads base_z.
void height_scan(const WorldMaps& maps, const LocalMapsConfig& config, const PlanarPose& pose,
                 double base_z, float* scan);

}  // namespace hipan
