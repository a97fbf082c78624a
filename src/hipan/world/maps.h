// maps derived from a world on one regular grid (0.1 m by default):
//  - 3d occupancy voxels;
//  - the 2.5d elevation map: the highest occupied surface per column;
//  - the clearance map: the free vertical gap above the ground per cell.
// a cell (or voxel) is covered by a box when their footprints (volumes)
// overlap with positive area, so thin or yawed boxes are never missed.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "hipan/world/world.h"

namespace hipan {

struct MapsConfig {
  double resolution{0.1};  // metres; the paper's local maps are at 0.1 m (§IV-B)
  double z_top{2.0};       // voxels span [z_bottom, z_top]; z_bottom is below the lowest ground
};

/// Clearance where nothing is overhead.
inline constexpr float kNoCeiling = std::numeric_limits<float>::infinity();

struct WorldMaps {
  double resolution{0.1};
  int nx{0}, ny{0}, nz{0};
  double z_bottom{0.0};             // z of the lowest voxel's floor
  std::vector<float> ground;        // (ny x nx) ground height at the cell centre
  std::vector<float> elevation;     // (ny x nx) highest occupied surface
  std::vector<float> clearance;     // (ny x nx) free gap above the ground, kNoCeiling if none
  std::vector<float> ceiling;       // (ny x nx) lowest box bottom above the ground (absolute z)
  std::vector<uint8_t> occupancy;   // (nz x ny x nx) 1 = occupied
  std::vector<uint64_t> column_bits;  // (ny x nx) bit iz = occupancy of voxel iz; empty when nz > 64

  static WorldMaps build(const World& world, const MapsConfig& config = {});

  size_t index(int ix, int iy) const { return static_cast<size_t>(iy) * nx + ix; }
  bool in_grid(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < nx && iy < ny; }
  int cell_x(double x) const { return static_cast<int>(std::floor(x / resolution)); }
  int cell_y(double y) const { return static_cast<int>(std::floor(y / resolution)); }
  double center_x(int ix) const { return (ix + 0.5) * resolution; }
  double center_y(int iy) const { return (iy + 0.5) * resolution; }
  bool occupied(int ix, int iy, int iz) const {
    return occupancy[(static_cast<size_t>(iz) * ny + iy) * nx + ix] != 0;
  }
};

}  // namespace hipan
