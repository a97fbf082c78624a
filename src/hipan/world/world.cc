#include "hipan/world/world.h"

#include <algorithm>
#include <cmath>

namespace hipan {

const char* box_kind_name(BoxKind kind) {
  switch (kind) {
    case BoxKind::kWall: return "wall";
    case BoxKind::kTable: return "table";
    case BoxKind::kFloating: return "floating";
    case BoxKind::kBlock: return "block";
    case BoxKind::kTile: return "tile";
  }
  return "block";
}

bool parse_box_kind(const std::string& name, BoxKind* kind) {
  for (BoxKind k : {BoxKind::kWall, BoxKind::kTable, BoxKind::kFloating, BoxKind::kBlock,
                    BoxKind::kTile}) {
    if (name == box_kind_name(k)) {
      *kind = k;
      return true;
    }
  }
  return false;
}

std::array<Vec2, 4> Box::corners() const {
  const Vec2 c(center.x(), center.y());
  const double hx = half_extents.x(), hy = half_extents.y();
  return {c + rotate({hx, hy}, yaw), c + rotate({-hx, hy}, yaw), c + rotate({-hx, -hy}, yaw),
          c + rotate({hx, -hy}, yaw)};
}

bool Box::contains_xy(double x, double y) const {
  const Vec2 local = rotate(Vec2(x - center.x(), y - center.y()), -yaw);
  constexpr double kEps = 1e-9;
  return std::abs(local.x()) <= half_extents.x() + kEps &&
         std::abs(local.y()) <= half_extents.y() + kEps;
}

Vec2 Box::aabb_half() const {
  const double c = std::abs(std::cos(yaw)), s = std::abs(std::sin(yaw));
  return {c * half_extents.x() + s * half_extents.y(), s * half_extents.x() + c * half_extents.y()};
}

bool Box::overlaps_rect(double x0, double y0, double x1, double y1) const {
  // separating axes: the rectangle's x and y, and the box's two local axes.
  // a gap of 1e-9 or more on any axis means no overlap of positive area.
  constexpr double kEps = 1e-9;
  const Vec2 ah = aabb_half();
  if (center.x() + ah.x() <= x0 + kEps || center.x() - ah.x() >= x1 - kEps) return false;
  if (center.y() + ah.y() <= y0 + kEps || center.y() - ah.y() >= y1 - kEps) return false;
  const double c = std::cos(yaw), s = std::sin(yaw);
  const Vec2 rc(0.5 * (x0 + x1) - center.x(), 0.5 * (y0 + y1) - center.y());
  const double rhx = 0.5 * (x1 - x0), rhy = 0.5 * (y1 - y0);
  const Vec2 axes[2] = {{c, s}, {-s, c}};
  const double box_half[2] = {half_extents.x(), half_extents.y()};
  for (int a = 0; a < 2; ++a) {
    const double dist = std::abs(rc.dot(axes[a]));
    const double rect_radius = rhx * std::abs(axes[a].x()) + rhy * std::abs(axes[a].y());
    if (dist >= box_half[a] + rect_radius - kEps) return false;
  }
  return true;
}

double Heightfield::sample(double x, double y) const {
  if (nx == 0 || ny == 0) return 0.0;
  const double fx = std::clamp(x / resolution - 0.5, 0.0, static_cast<double>(nx - 1));
  const double fy = std::clamp(y / resolution - 0.5, 0.0, static_cast<double>(ny - 1));
  const int ix = std::min(static_cast<int>(fx), nx - 2 < 0 ? 0 : nx - 2);
  const int iy = std::min(static_cast<int>(fy), ny - 2 < 0 ? 0 : ny - 2);
  const int ix1 = std::min(ix + 1, nx - 1), iy1 = std::min(iy + 1, ny - 1);
  const double tx = fx - ix, ty = fy - iy;
  const double h00 = at(ix, iy), h10 = at(ix1, iy), h01 = at(ix, iy1), h11 = at(ix1, iy1);
  return (1 - ty) * ((1 - tx) * h00 + tx * h10) + ty * ((1 - tx) * h01 + tx * h11);
}

double Heightfield::min_height() const {
  return heights.empty() ? 0.0 : *std::min_element(heights.begin(), heights.end());
}

double Heightfield::max_height() const {
  return heights.empty() ? 0.0 : *std::max_element(heights.begin(), heights.end());
}

World make_flat_world(Vec2 size, double resolution) {
  World w;
  w.family = "flat";
  w.size = size;
  w.ground.resolution = resolution;
  w.ground.nx = std::max(1, static_cast<int>(std::lround(size.x() / resolution)));
  w.ground.ny = std::max(1, static_cast<int>(std::lround(size.y() / resolution)));
  w.ground.heights.assign(static_cast<size_t>(w.ground.nx) * w.ground.ny, 0.0f);
  return w;
}

}  // namespace hipan
