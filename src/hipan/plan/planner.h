// the privileged planner of one world: maps, posture-aware traversability,
// the gvd, and the searches on top (any-angle shortest feasible paths, and
// a* that keeps to the gvd for the path-guided curriculum).
#pragma once

#include <string>
#include <vector>

#include "hipan/plan/gvd.h"
#include "hipan/plan/path.h"
#include "hipan/plan/search.h"
#include "hipan/world/world.h"

namespace hipan {

struct PlannerConfig {
  MapsConfig maps;
  RobotShapeConfig shape;
  TraversabilityConfig traversability;
  GvdConfig gvd;
  double off_gvd_weight{4.0};  // cost factor for cells off the diagram in gvd_path

  static PlannerConfig from_config(const ConfigReader& c);
  /// configs/nav/planner.yaml (its numbers are the defaults above; a test holds them equal).
  static PlannerConfig load_default();
};

/// The geodesic cost-to-go to one goal over the planner's move graph (plan/search cost_to_go),
/// readable at any point.
struct CostToGo {
  int nx{0}, ny{0};
  double resolution{0.1};
  std::vector<float> cells;  // (ny x nx) metres, +inf where the goal cannot be reached
  /// Bilinear over the four cell centres round p, renormalised over the finite ones; +inf
  /// when none of them reaches the goal.
  double at(Vec2 p) const;
};

class Planner {
 public:
  explicit Planner(const World& world, const PlannerConfig& config = {});

  const World& world() const { return world_; }
  const WorldMaps& maps() const { return maps_; }
  const RobotShape& shape() const { return shape_; }
  const Traversability& traversability() const { return trav_; }
  const Gvd& gvd() const { return gvd_; }
  const std::vector<int>& components() const { return components_; }

  /// Cells where the robot stands in its nominal posture at every heading, inside a
  /// connected region (task starts and goals, spawns).
  std::vector<int> standing_cells() const;
  /// Cell index of a point, or -1 outside the grid.
  int cell_of(Vec2 p) const;
  Vec2 cell_center(int cell) const;
  /// Throws UsageError if p is outside the map or no posture fits there.
  void check_endpoint(Vec2 p, const std::string& what) const;

  /// The shortest feasible path (any-angle); found = false if none exists.
  PlannedPath shortest_path(Vec2 from, Vec2 to) const;
  /// A* that keeps to the gvd where it can (SPEC §5, PGCL).
  PlannedPath gvd_path(Vec2 from, Vec2 to) const;
  /// The geodesic cost-to-go to `goal` from everywhere (the potential of issue #44's progress term).
  CostToGo cost_to_go(Vec2 goal) const;

 private:
  PlannedPath to_path(const GridPath& grid, Vec2 from, Vec2 to) const;
  const World& world_;
  PlannerConfig config_;
  WorldMaps maps_;
  RobotShape shape_;
  Traversability trav_;
  Gvd gvd_;
  std::vector<int> components_;
  std::vector<float> gvd_weights_;
};

}  // namespace hipan
