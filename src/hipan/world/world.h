// the world: a ground heightfield plus a list of (yawed) boxes. this is the
// one description every other layer builds from (maps, mujoco scene, ray
// casting, planner).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hipan/core/math.h"

namespace hipan {

enum class BoxKind : uint8_t { kWall, kTable, kFloating, kBlock, kTile };

/// "wall", "table", "floating", "block", "tile".
const char* box_kind_name(BoxKind kind);
/// Parses a kind name; returns false if unknown.
bool parse_box_kind(const std::string& name, BoxKind* kind);

/// A box with a kind, centre, half extents and a yaw about +z.
struct Box {
  BoxKind kind{BoxKind::kBlock};
  Vec3 center{Vec3::Zero()};
  Vec3 half_extents{Vec3::Constant(0.5)};
  double yaw{0.0};

  double bottom() const { return center.z() - half_extents.z(); }
  double top() const { return center.z() + half_extents.z(); }
  /// The four footprint corners, counter-clockwise.
  std::array<Vec2, 4> corners() const;
  /// True if the point (x, y) lies inside the footprint (boundary included).
  bool contains_xy(double x, double y) const;
  /// True if the footprint and the axis-aligned rectangle [x0,x1]x[y0,y1]
  /// overlap with positive area (separating axis test).
  bool overlaps_rect(double x0, double y0, double x1, double y1) const;
  /// Half extents of the axis-aligned bounding rectangle of the footprint.
  Vec2 aabb_half() const;
};

/// Ground heights on a regular grid; the cell centre of (ix, iy) is at
/// ((ix + 0.5) res, (iy + 0.5) res), row-major heights[iy * nx + ix].
struct Heightfield {
  double resolution{0.1};
  int nx{0}, ny{0};
  std::vector<float> heights;  // (ny x nx)

  float at(int ix, int iy) const { return heights[static_cast<size_t>(iy) * nx + ix]; }
  float& at(int ix, int iy) { return heights[static_cast<size_t>(iy) * nx + ix]; }
  /// Bilinear interpolation between cell centres, clamped at the border.
  double sample(double x, double y) const;
  double min_height() const;
  double max_height() const;
};

/// A world spans [0, size.x] x [0, size.y].
struct World {
  std::string family{"custom"};
  uint64_t seed{0};
  // the obstacle placement's draw (generate_world): 0 the first; a later one when the first left the
  // free space too broken for the benchmark's tasks (plan/task_sampler generate_task_world)
  int attempt{0};
  Vec2 size{20.0, 20.0};
  Heightfield ground;
  std::vector<Box> boxes;

  bool inside(double x, double y) const {
    return x >= 0.0 && y >= 0.0 && x <= size.x() && y <= size.y();
  }
  double ground_height(double x, double y) const { return ground.sample(x, y); }
};

/// A flat world of the given size (heights 0) with no boxes.
World make_flat_world(Vec2 size, double resolution = 0.1);

}  // namespace hipan
