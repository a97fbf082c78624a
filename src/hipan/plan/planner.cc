#include "hipan/plan/planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hipan/core/error.h"
#include "hipan/world/family.h"

namespace hipan {

PlannerConfig PlannerConfig::from_config(const ConfigReader& c) {
  PlannerConfig p;
  p.maps.resolution = c.child("maps").get_positive("resolution", p.maps.resolution);
  p.maps.z_top = c.child("maps").get_positive("z_top", p.maps.z_top);
  p.shape = RobotShapeConfig::from_config(c.child("shape"));
  const ConfigReader t = c.child("traversability");
  p.traversability.headings = static_cast<int>(t.get_int("headings", p.traversability.headings));
  if (p.traversability.headings < 1) t.fail("headings", "a positive integer");
  p.traversability.rolls = t.get_doubles("rolls", p.traversability.rolls);
  p.gvd.min_clearance = c.child("gvd").get_nonnegative("min_clearance", p.gvd.min_clearance);
  p.off_gvd_weight = c.child("gvd").get_positive("off_gvd_weight", p.off_gvd_weight);
  return p;
}

PlannerConfig PlannerConfig::load_default() {
  const ConfigReader c = ConfigReader::load(config_dir() / "nav" / "planner.yaml");
  PlannerConfig p = from_config(c);
  c.check_unknown();
  return p;
}

Planner::Planner(const World& world, const PlannerConfig& config)
    : world_(world),
      config_(config),
      maps_(WorldMaps::build(world, config.maps)),
      shape_(config.shape),
      trav_(Traversability::build(maps_, shape_, config.traversability)),
      gvd_(Gvd::build(trav_, config.gvd)),
      components_(connected_components(trav_)) {
  gvd_weights_.resize(gvd_.voronoi.size());
  for (size_t i = 0; i < gvd_weights_.size(); ++i) {
    gvd_weights_[i] = gvd_.voronoi[i] ? 1.0f : static_cast<float>(config.off_gvd_weight);
  }
}

std::vector<int> Planner::standing_cells() const {
  std::vector<int> cells;
  for (size_t c = 0; c < trav_.standing.size(); ++c) {
    if (trav_.standing[c] && components_[c] >= 0) cells.push_back(static_cast<int>(c));
  }
  return cells;
}

int Planner::cell_of(Vec2 p) const {
  const int ix = maps_.cell_x(p.x()), iy = maps_.cell_y(p.y());
  if (!maps_.in_grid(ix, iy)) return -1;
  return iy * maps_.nx + ix;
}

double CostToGo::at(Vec2 p) const {
  // the four cell centres round p: (ix, iy) .. (ix + 1, iy + 1), weights by the position between them
  const double fx = p.x() / resolution - 0.5, fy = p.y() / resolution - 0.5;
  const int ix = static_cast<int>(std::floor(fx)), iy = static_cast<int>(std::floor(fy));
  const double tx = fx - ix, ty = fy - iy;
  double sum = 0, weight = 0;
  for (int dy = 0; dy < 2; ++dy) {
    for (int dx = 0; dx < 2; ++dx) {
      const int x = ix + dx, y = iy + dy;
      if (x < 0 || y < 0 || x >= nx || y >= ny) continue;
      const float v = cells[static_cast<size_t>(y) * nx + x];
      if (!std::isfinite(v)) continue;
      const double w = (dx ? tx : 1 - tx) * (dy ? ty : 1 - ty);
      sum += w * v, weight += w;
    }
  }
  return weight > 1e-9 ? sum / weight : std::numeric_limits<double>::infinity();
}

CostToGo Planner::cost_to_go(Vec2 goal) const {
  CostToGo c;
  c.nx = maps_.nx, c.ny = maps_.ny, c.resolution = maps_.resolution;
  c.cells = hipan::cost_to_go(trav_, cell_of(goal));
  return c;
}

Vec2 Planner::cell_center(int cell) const {
  return {maps_.center_x(cell % maps_.nx), maps_.center_y(cell / maps_.nx)};
}

void Planner::check_endpoint(Vec2 p, const std::string& what) const {
  if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !world_.inside(p.x(), p.y()) ||
      cell_of(p) < 0) {
    throw UsageError(what + " (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) +
                     ") is outside the map [0, " + std::to_string(world_.size.x()) + "] x [0, " +
                     std::to_string(world_.size.y()) + "]");
  }
  const int c = cell_of(p);
  if (!trav_.passable_any(c % maps_.nx, c / maps_.nx)) {
    throw UsageError(what + " (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) +
                     ") is inside an obstacle: no posture of the robot fits there");
  }
}

PlannedPath Planner::to_path(const GridPath& grid, Vec2 from, Vec2 to) const {
  PlannedPath path;
  if (!grid.found) return path;
  path.found = true;
  // the exact endpoints join the cell-centre polyline (short hops inside a cell)
  path.points.push_back(from);
  for (int c : grid.cells) {
    const Vec2 p = cell_center(c);
    if ((p - path.points.back()).norm() > 1e-9) path.points.push_back(p);
  }
  if ((to - path.points.back()).norm() > 1e-9) path.points.push_back(to);
  if (path.points.size() == 1) path.points.push_back(to);
  // skip the first and last cell centres where the exact endpoint sees past them
  auto sees = [&](Vec2 a, Vec2 b) { return line_of_sight(trav_, a.x(), a.y(), b.x(), b.y()); };
  if (path.points.size() > 2 && sees(path.points[0], path.points[2])) {
    path.points.erase(path.points.begin() + 1);
  }
  const size_t n = path.points.size();
  if (n > 2 && sees(path.points[n - 3], path.points[n - 1])) path.points.erase(path.points.end() - 2);
  // the posture each stretch needs: the lowest over the cells it crosses
  const Posture nominal = shape_.nominal();
  for (size_t i = 1; i < path.points.size(); ++i) {
    PathSegment seg;
    seg.posture = nominal;
    const int a = cell_of(path.points[i - 1]), b = cell_of(path.points[i]);
    const Vec2 d = path.points[i] - path.points[i - 1];
    const int k = trav_.heading_class(std::atan2(d.y(), d.x()));
    for_each_cell_on_segment(a % maps_.nx, a / maps_.nx, b % maps_.nx, b / maps_.nx,
                             [&](int x, int y) {
                               if (!trav_.in_grid(x, y)) return;
                               const size_t idx = trav_.index(k, x, y);
                               if (trav_.passage[idx] == Passage::kNeedsPosture &&
                                   (!seg.needs_posture || trav_.height[idx] < seg.posture.height)) {
                                 seg.needs_posture = true;
                                 seg.posture = {trav_.height[idx], trav_.roll[idx]};
                               }
                             });
    path.segments.push_back(seg);
  }
  path.length = PlannedPath::polyline_length(path.points);
  return path;
}

PlannedPath Planner::shortest_path(Vec2 from, Vec2 to) const {
  const int a = cell_of(from), b = cell_of(to);
  if (a < 0 || b < 0 || components_[a] < 0 || components_[a] != components_[b]) return {};
  PlannedPath p = to_path(any_angle(trav_, a, b), from, to);
  p.method = "any-angle";
  return p;
}

PlannedPath Planner::gvd_path(Vec2 from, Vec2 to) const {
  const int a = cell_of(from), b = cell_of(to);
  if (a < 0 || b < 0 || components_[a] < 0 || components_[a] != components_[b]) return {};
  PlannedPath p = to_path(astar(trav_, a, b, &gvd_weights_), from, to);
  p.method = "gvd-astar";
  return p;
}

}  // namespace hipan
