#include "hipan/world/maps.h"

#include <algorithm>
#include <cmath>

#include "hipan/core/error.h"

namespace hipan {

WorldMaps WorldMaps::build(const World& world, const MapsConfig& config) {
  require(config.resolution > 0, "maps", "resolution must be positive");
  WorldMaps m;
  const double res = config.resolution;
  m.resolution = res;
  m.nx = std::max(1, static_cast<int>(std::ceil(world.size.x() / res - 1e-9)));
  m.ny = std::max(1, static_cast<int>(std::ceil(world.size.y() / res - 1e-9)));
  const size_t ncell = static_cast<size_t>(m.nx) * m.ny;
  m.ground.resize(ncell);
  for (int iy = 0; iy < m.ny; ++iy) {
    for (int ix = 0; ix < m.nx; ++ix) {
      m.ground[m.index(ix, iy)] =
          static_cast<float>(world.ground_height(m.center_x(ix), m.center_y(iy)));
    }
  }
  const double gmin = *std::min_element(m.ground.begin(), m.ground.end());
  m.z_bottom = std::floor(std::min(0.0, gmin) / res) * res;
  m.nz = std::max(1, static_cast<int>(std::ceil((config.z_top - m.z_bottom) / res - 1e-9)));
  m.elevation = m.ground;
  m.ceiling.assign(ncell, kNoCeiling);
  m.occupancy.assign(ncell * m.nz, 0);

  // ground fills every voxel whose floor is below the ground at the cell centre
  for (int iy = 0; iy < m.ny; ++iy) {
    for (int ix = 0; ix < m.nx; ++ix) {
      const double g = m.ground[m.index(ix, iy)];
      for (int iz = 0; iz < m.nz && m.z_bottom + iz * res < g - 1e-9; ++iz) {
        m.occupancy[(static_cast<size_t>(iz) * m.ny + iy) * m.nx + ix] = 1;
      }
    }
  }

  // rasterise each box over the cells of its bounding rectangle
  for (const Box& b : world.boxes) {
    const Vec2 ah = b.aabb_half();
    const int x0 = std::max(0, static_cast<int>(std::floor((b.center.x() - ah.x()) / res)));
    const int x1 = std::min(m.nx - 1, static_cast<int>(std::floor((b.center.x() + ah.x()) / res)));
    const int y0 = std::max(0, static_cast<int>(std::floor((b.center.y() - ah.y()) / res)));
    const int y1 = std::min(m.ny - 1, static_cast<int>(std::floor((b.center.y() + ah.y()) / res)));
    // voxel layers the box overlaps with positive thickness
    const int z0 = std::max(0, static_cast<int>(std::floor((b.bottom() - m.z_bottom) / res + 1e-9)));
    const int z1 =
        std::min(m.nz - 1, static_cast<int>(std::ceil((b.top() - m.z_bottom) / res - 1e-9)) - 1);
    for (int iy = y0; iy <= y1; ++iy) {
      for (int ix = x0; ix <= x1; ++ix) {
        if (!b.overlaps_rect(ix * res, iy * res, (ix + 1) * res, (iy + 1) * res)) continue;
        const size_t c = m.index(ix, iy);
        m.elevation[c] = std::max(m.elevation[c], static_cast<float>(b.top()));
        if (b.top() > m.ground[c] + 1e-9) {
          m.ceiling[c] = std::min(m.ceiling[c], static_cast<float>(b.bottom()));
        }
        for (int iz = z0; iz <= z1; ++iz) {
          m.occupancy[(static_cast<size_t>(iz) * m.ny + iy) * m.nx + ix] = 1;
        }
      }
    }
  }

  // the same voxels by column, as bits (nz <= 64): a column's occupancy in one load
  if (m.nz <= 64) {
    m.column_bits.assign(ncell, 0);
    for (int iz = 0; iz < m.nz; ++iz) {
      const uint8_t* layer = m.occupancy.data() + static_cast<size_t>(iz) * ncell;
      for (size_t c = 0; c < ncell; ++c) {
        if (layer[c]) m.column_bits[c] |= uint64_t{1} << iz;
      }
    }
  }
  m.clearance.resize(ncell);
  for (size_t c = 0; c < ncell; ++c) {
    m.clearance[c] = std::isinf(m.ceiling[c]) ? kNoCeiling
                                              : std::max(0.0f, m.ceiling[c] - m.ground[c]);
  }
  return m;
}

}  // namespace hipan
