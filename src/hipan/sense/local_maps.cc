#include "hipan/sense/local_maps.h"

#include <algorithm>
#include <cmath>

namespace hipan {

namespace {

GridAxis read_axis(const ConfigReader& c, const std::string& key, GridAxis fallback) {
  if (!c.has(key)) return fallback;
  const ConfigReader a = c.child(key);
  GridAxis g;
  g.n = static_cast<int>(a.get_int("n", fallback.n));
  if (g.n < 1 || g.n > 256) a.fail("n", "a cell count between 1 and 256");
  g.start = a.get_double("start", fallback.start);
  g.step = a.get_positive("step", fallback.step);
  return g;
}

// nearest map cell of a world point, or -1 outside
inline int cell_at(const WorldMaps& m, double x, double y) {
  if (!(x >= 0 && y >= 0)) return -1;  // also refuses nan
  const int ix = static_cast<int>(x / m.resolution), iy = static_cast<int>(y / m.resolution);
  return ix < m.nx && iy < m.ny ? iy * m.nx + ix : -1;
}

// the same in cell units (x, y already divided by the resolution): the crops' hot loop
inline int cell_at_scaled(const WorldMaps& m, double gx, double gy) {
  if (!(gx >= 0 && gy >= 0)) return -1;
  const int ix = static_cast<int>(gx), iy = static_cast<int>(gy);
  return ix < m.nx && iy < m.ny ? iy * m.nx + ix : -1;
}

}  // namespace

LocalMapsConfig LocalMapsConfig::from_config(const ConfigReader& c) {
  LocalMapsConfig m;
  m.map3d_x = read_axis(c, "map3d_x", m.map3d_x);
  m.map3d_y = read_axis(c, "map3d_y", m.map3d_y);
  m.map3d_z = read_axis(c, "map3d_z", m.map3d_z);
  m.map25d_x = read_axis(c, "map25d_x", m.map25d_x);
  m.map25d_y = read_axis(c, "map25d_y", m.map25d_y);
  m.elevation_clip = c.get_positive("elevation_clip", m.elevation_clip);
  m.scan_x = read_axis(c, "scan_x", m.scan_x);
  m.scan_y = read_axis(c, "scan_y", m.scan_y);
  return m;
}

void crop_local_maps(const WorldMaps& m, const LocalMapsConfig& c, const PlanarPose& pose,
                     float* map3d, float* map25d) {
  const double cs = std::cos(pose.yaw), sn = std::sin(pose.yaw);
  const int centre = cell_at(m, pose.x, pose.y);
  const double g0 = centre >= 0 ? m.ground[centre] : 0.0;
  const size_t layer = static_cast<size_t>(m.nx) * m.ny;
  // 3d occupancy: the voxel holding each cell centre; the layers are the same for every column
  constexpr int kMaxLayers = 256;
  int layers[kMaxLayers];
  const int nz = std::min(c.map3d_z.n, kMaxLayers);
  for (int iz = 0; iz < nz; ++iz) {
    layers[iz] = static_cast<int>(std::floor((g0 + c.map3d_z.at(iz) - m.z_bottom) / m.resolution));
  }
  // with column bits (and every layer inside the voxel grid) a column is one load
  bool bits = !m.column_bits.empty();
  for (int iz = 0; iz < nz && bits; ++iz) bits = layers[iz] >= 0 && layers[iz] < m.nz;
  const double inv = 1.0 / m.resolution;
  for (int ix = 0; ix < c.map3d_x.n; ++ix) {
    const double lx = c.map3d_x.at(ix);
    // world point of (lx, ly) in cell units, stepped along y
    double gx = (pose.x + cs * lx - sn * c.map3d_y.start) * inv, gy = (pose.y + sn * lx + cs * c.map3d_y.start) * inv;
    const double sx = -sn * c.map3d_y.step * inv, sy = cs * c.map3d_y.step * inv;
    for (int iy = 0; iy < c.map3d_y.n; ++iy, gx += sx, gy += sy) {
      const int cell = cell_at_scaled(m, gx, gy);
      float* out = map3d + (static_cast<size_t>(ix) * c.map3d_y.n + iy) * c.map3d_z.n;
      if (bits && cell >= 0) {
        const uint64_t col = m.column_bits[cell];
        for (int iz = 0; iz < nz; ++iz) out[iz] = static_cast<float>((col >> layers[iz]) & 1u);
        continue;
      }
      for (int iz = 0; iz < nz; ++iz) {
        const int vz = layers[iz];
        if (cell < 0 || vz < 0) {
          out[iz] = 1.0f;  // outside the world, or below the voxel grid (solid ground)
        } else if (vz >= m.nz) {
          out[iz] = 0.0f;  // above the voxel grid: free
        } else {
          out[iz] = m.occupancy[static_cast<size_t>(vz) * layer + cell];
        }
      }
    }
  }
  // 2.5d elevation relative to the ground under the robot
  const float clip = static_cast<float>(c.elevation_clip);
  for (int ix = 0; ix < c.map25d_x.n; ++ix) {
    const double lx = c.map25d_x.at(ix);
    double gx = (pose.x + cs * lx - sn * c.map25d_y.start) * inv, gy = (pose.y + sn * lx + cs * c.map25d_y.start) * inv;
    const double sx = -sn * c.map25d_y.step * inv, sy = cs * c.map25d_y.step * inv;
    for (int iy = 0; iy < c.map25d_y.n; ++iy, gx += sx, gy += sy) {
      const int cell = cell_at_scaled(m, gx, gy);
      map25d[ix * c.map25d_y.n + iy] =
          cell < 0 ? clip : std::clamp(static_cast<float>(m.elevation[cell] - g0), -clip, clip);
    }
  }
}

void height_scan(const WorldMaps& m, const LocalMapsConfig& c, const PlanarPose& pose, double base_z,
                 float* scan) {
  const double cs = std::cos(pose.yaw), sn = std::sin(pose.yaw);
  for (int ix = 0; ix < c.scan_x.n; ++ix) {
    const double lx = c.scan_x.at(ix);
    for (int iy = 0; iy < c.scan_y.n; ++iy) {
      const double ly = c.scan_y.at(iy);
      const int cell = cell_at(m, pose.x + cs * lx - sn * ly, pose.y + sn * lx + cs * ly);
      scan[ix * c.scan_y.n + iy] = static_cast<float>(base_z - (cell < 0 ? 0.0 : m.elevation[cell]));
    }
  }
}

}  // namespace hipan
