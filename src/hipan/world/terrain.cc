#include "hipan/world/terrain.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "hipan/core/error.h"
#include "hipan/core/math.h"
#include "hipan/core/rng.h"

namespace hipan {

const char* terrain_type_name(TerrainType type) {
  switch (type) {
    case TerrainType::kFlat: return "flat";
    case TerrainType::kSlope: return "slope";
    case TerrainType::kStairsUp: return "stairs_up";
    case TerrainType::kStairsDown: return "stairs_down";
    case TerrainType::kHoles: return "holes";
    case TerrainType::kObstacles: return "obstacles";
  }
  return "?";
}

TerrainConfig TerrainConfig::from_config(const ConfigReader& c) {
  TerrainConfig t;
  t.levels = static_cast<int>(c.get_int("levels", t.levels));
  if (t.levels < 1) c.fail("levels", "a positive number of levels");
  if (c.has("types")) {
    t.types.clear();
    for (const std::string& name : c.get_strings("types", {})) {
      bool found = false;
      for (TerrainType k : {TerrainType::kFlat, TerrainType::kSlope, TerrainType::kStairsUp, TerrainType::kStairsDown,
                            TerrainType::kHoles, TerrainType::kObstacles}) {
        if (name == terrain_type_name(k)) t.types.push_back(k), found = true;
      }
      if (!found) c.fail("types", "a list of flat, slope, stairs_up, stairs_down, holes, obstacles");
    }
    if (t.types.empty()) c.fail("types", "at least one terrain type");
  }
  t.tile_size = c.get_positive("tile_size", t.tile_size);
  t.border = c.get_nonnegative("border", t.border);
  t.resolution = c.get_positive("resolution", t.resolution);
  t.platform = c.get_positive("platform", t.platform);
  t.roughness_max = c.get_nonnegative("roughness_max", t.roughness_max);
  t.slope_max = c.get_nonnegative("slope_max", t.slope_max);
  t.step_height = c.get_range("step_height", t.step_height);
  t.step_width = c.get_positive("step_width", t.step_width);
  t.hole_fraction = c.get_range("hole_fraction", t.hole_fraction);
  t.hole_size = c.get_positive("hole_size", t.hole_size);
  t.hole_depth = c.get_positive("hole_depth", t.hole_depth);
  if (t.platform >= t.tile_size) c.fail("platform", "a platform smaller than tile_size");
  if (c.has("obstacles")) {
    const ConfigReader o = c.child("obstacles");
    t.walls = o.get_range("walls", t.walls);
    t.wall_length = o.get_range("wall_length", t.wall_length);
    t.wall_thickness = o.get_positive("wall_thickness", t.wall_thickness);
    t.wall_height = o.get_positive("wall_height", t.wall_height);
    t.posts = o.get_range("posts", t.posts);
    const std::vector<double> bar = o.get_doubles("bar_clearance", {t.bar_clearance[0], t.bar_clearance[1]});
    if (bar.size() != 2) o.fail("bar_clearance", "[at d = 0, at d = 1] in m");
    t.bar_clearance = {bar[0], bar[1]};
    t.bar_length = o.get_positive("bar_length", t.bar_length);
    if (t.walls[0] < 0 || t.walls[1] < 0 || t.posts[0] < 0 || t.posts[1] < 0) o.fail("walls", "counts >= 0");
    if (t.wall_length[0] <= 0) o.fail("wall_length", "a range of positive lengths, m");
    if (t.bar_clearance[0] <= 0 || t.bar_clearance[1] <= 0) o.fail("bar_clearance", "positive clearances, m");
    o.check_unknown();
  }
  return t;
}

bool Terrain::tile_of(double x, double y, int* level, int* column) const {
  const double u = x - config.border, v = y - config.border;
  if (u < 0 || v < 0 || u >= config.levels * config.tile_size || v >= columns() * config.tile_size) return false;
  *level = std::min(config.levels - 1, static_cast<int>(u / config.tile_size));
  *column = std::min(columns() - 1, static_cast<int>(v / config.tile_size));
  return true;
}

Vec2 Terrain::tile_center(int level, int column) const {
  return {config.border + (level + 0.5) * config.tile_size, config.border + (column + 0.5) * config.tile_size};
}

namespace {

// the height at (u, v), metres from the tile centre, of one tile type at difficulty d. the tile's
// edge is at height 0, so neighbouring tiles meet without a cliff; pyramids are square.
double tile_height(const TerrainConfig& c, TerrainType type, double d, double u, double v) {
  const double cheb = std::max(std::abs(u), std::abs(v));
  const double inward = std::clamp(c.tile_size / 2 - cheb, 0.0, (c.tile_size - c.platform) / 2);
  switch (type) {
    case TerrainType::kFlat:
    case TerrainType::kHoles:
    case TerrainType::kObstacles: return 0.0;
    case TerrainType::kSlope: return c.slope_max * d * inward;  // the platform is the summit
    case TerrainType::kStairsUp:    // the platform is the top: robots walk down, then back up
    case TerrainType::kStairsDown: {  // the platform is a pit: robots climb out
      const double h = c.step_height[0] + d * (c.step_height[1] - c.step_height[0]);
      const double steps = std::floor(inward / c.step_width);
      return (type == TerrainType::kStairsUp ? 1.0 : -1.0) * h * steps;
    }
  }
  return 0.0;
}

// a count between [0] at d = 0 and [1] at d = 1, rounded
int count_at(const std::array<double, 2>& range, double d) {
  return static_cast<int>(std::lround(range[0] + d * (range[1] - range[0])));
}

// one obstacle tile's walls, posts and bar, placed outside the platform (with a 0.2 m gap, so a
// spawn never starts in contact) and inside the tile (0.3 m from its edge), each box drawn again
// until it fits, at most 20 times. walls and posts stand 5 cm deep in the rough ground; the bar
// floats at its clearance above the ground
void add_obstacles(const Terrain& t, int level, int column, Rng& rng, std::vector<Box>* out) {
  const TerrainConfig& c = t.config;
  const double d = c.difficulty(level);
  const Vec2 centre = t.tile_center(level, column);
  const double keep_out = c.platform / 2 + 0.2, reach = c.tile_size / 2 - 0.3;
  auto place = [&](Box b) {
    for (int attempt = 0; attempt < 20; ++attempt) {
      const double r = rng.uniform(keep_out, reach), phi = rng.uniform(-kPi, kPi);
      b.center.x() = centre.x() + r * std::cos(phi);
      b.center.y() = centre.y() + r * std::sin(phi);
      b.yaw = rng.uniform(-kPi, kPi);
      const bool on_platform = b.overlaps_rect(centre.x() - keep_out, centre.y() - keep_out, centre.x() + keep_out,
                                               centre.y() + keep_out);
      const Vec2 half = b.aabb_half();
      const bool outside = std::abs(b.center.x() - centre.x()) + half.x() > c.tile_size / 2 ||
                           std::abs(b.center.y() - centre.y()) + half.y() > c.tile_size / 2;
      if (!on_platform && !outside) {
        out->push_back(b);
        return;
      }
    }
  };
  const double sunk = 0.05;
  for (int k = 0; k < count_at(c.walls, d); ++k) {
    Box b;
    b.kind = BoxKind::kWall;
    b.half_extents = {0.5 * rng.uniform(c.wall_length[0], c.wall_length[1]), 0.5 * c.wall_thickness,
                      0.5 * (c.wall_height + sunk)};
    b.center.z() = b.half_extents.z() - sunk;
    place(b);
  }
  for (int k = 0; k < count_at(c.posts, d); ++k) {
    Box b;
    b.kind = BoxKind::kWall;
    b.half_extents = {0.5 * c.wall_thickness, 0.5 * c.wall_thickness, 0.5 * (c.wall_height + sunk)};
    b.center.z() = b.half_extents.z() - sunk;
    place(b);
  }
  Box bar;
  bar.kind = BoxKind::kFloating;
  const double clearance = c.bar_clearance[0] + d * (c.bar_clearance[1] - c.bar_clearance[0]);
  bar.half_extents = {0.5 * std::min(c.bar_length, 2 * (reach - keep_out) + 0.5), 0.04, 0.03};
  bar.center.z() = clearance + bar.half_extents.z();
  place(bar);
}

}  // namespace

Terrain make_terrain(const TerrainConfig& c, uint64_t seed) {
  Terrain t;
  t.config = c;
  World& w = t.world;
  w.family = "terrain";
  w.seed = seed;
  w.size = {2 * c.border + c.levels * c.tile_size, 2 * c.border + t.columns() * c.tile_size};
  Heightfield& g = w.ground;
  g.resolution = c.resolution;
  g.nx = static_cast<int>(std::lround(w.size.x() / c.resolution));
  g.ny = static_cast<int>(std::lround(w.size.y() / c.resolution));
  g.heights.assign(static_cast<size_t>(g.nx) * g.ny, 0.0f);
  Rng rng(seed, 0x7e44a1);
  // holes: on a grid of hole_size cells, each cell outside the platform is a hole with the level's probability
  const int hole_cells = std::max(1, static_cast<int>(std::lround(c.tile_size / c.hole_size)));
  std::vector<uint8_t> hole(static_cast<size_t>(c.levels) * t.columns() * hole_cells * hole_cells, 0);
  for (int l = 0; l < c.levels; ++l) {
    const double d = c.difficulty(l);
    const double p = c.hole_fraction[0] + d * (c.hole_fraction[1] - c.hole_fraction[0]);
    for (int col = 0; col < t.columns(); ++col) {
      for (int k = 0; k < hole_cells * hole_cells; ++k) {
        hole[(static_cast<size_t>(l) * t.columns() + col) * hole_cells * hole_cells + k] = rng.bernoulli(p) ? 1 : 0;
      }
    }
  }
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      const double x = (ix + 0.5) * c.resolution - c.border, y = (iy + 0.5) * c.resolution - c.border;
      if (x < 0 || y < 0 || x >= c.levels * c.tile_size || y >= t.columns() * c.tile_size) continue;
      const int l = std::min(c.levels - 1, static_cast<int>(x / c.tile_size));
      const int col = std::min(t.columns() - 1, static_cast<int>(y / c.tile_size));
      const double u = x - (l + 0.5) * c.tile_size, v = y - (col + 0.5) * c.tile_size;
      const TerrainType type = c.types[col];
      const double d = c.difficulty(l);
      double h = tile_height(c, type, d, u, v);
      const bool on_platform = std::max(std::abs(u), std::abs(v)) <= c.platform / 2;
      if ((type == TerrainType::kFlat || type == TerrainType::kSlope || type == TerrainType::kObstacles) && !on_platform) {
        h += rng.uniform(-0.5, 0.5) * c.roughness_max * d;
      }
      if (type == TerrainType::kHoles && !on_platform) {
        const double fx = x - l * c.tile_size, fy = y - col * c.tile_size;
        const int hx = std::min(hole_cells - 1, static_cast<int>(fx / c.hole_size));
        const int hy = std::min(hole_cells - 1, static_cast<int>(fy / c.hole_size));
        if (hole[(static_cast<size_t>(l) * t.columns() + col) * hole_cells * hole_cells + hy * hole_cells + hx]) {
          h -= c.hole_depth;
        }
      }
      g.at(ix, iy) = static_cast<float>(h);
    }
  }
  // the obstacle tiles' boxes, drawn after the ground (from their own stream: the other tiles keep theirs)
  Rng boxes(seed, 0x0b57ac1e);
  for (int col = 0; col < t.columns(); ++col) {
    if (c.types[col] != TerrainType::kObstacles) continue;
    for (int l = 0; l < c.levels; ++l) add_obstacles(t, l, col, boxes, &w.boxes);
  }
  return t;
}

}  // namespace hipan
