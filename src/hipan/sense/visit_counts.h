// the state count (SPEC §5's intrinsic reward r2) as a grid over the world,
// and its optional view as a channel beside M_2.5D: the teacher's memory of
// where it has been (issue #44, a declared departure: SPEC Departures). the
// training env and the teacher navigator keep one each, so what trains is
// what evaluates.
#pragma once

#include <cstdint>
#include <vector>

#include "hipan/core/math.h"
#include "hipan/sense/local_maps.h"

namespace hipan {

/// The value the visits channel shows for a cell visited `visits` times: 1 - 1/sqrt(1 + visits),
/// 0 for a cell never visited, 0.29 after one step in it, towards 1 the more it was visited.
float visit_channel_value(int visits);

/// Visit counts per `cell` m square over a world [0, size.x] x [0, size.y] (points outside it count
/// in the nearest border cell, as the training env always has). Clearing costs the visited cells
/// only.
class VisitCounts {
 public:
  VisitCounts() = default;
  VisitCounts(Vec2 world_size, double cell);
  /// One more visit of the cell holding (x, y); returns its count after it (saturating at 65535).
  int add(double x, double y);
  /// The count of the cell holding (x, y).
  int at(double x, double y) const;
  void clear();
  double cell() const { return cell_; }
  /// The visits channel (visit_channel_value) at M_2.5D's cell centres ([ix][iy], 31 x 21 for the
  /// paper's grid) around `pose`; centres outside the world read 0.
  void crop(const LocalMapsConfig& config, const PlanarPose& pose, float* out) const;

 private:
  int index(double x, double y) const;
  double cell_{0.5}, size_x_{0}, size_y_{0};
  int nx_{0}, ny_{0};
  std::vector<uint16_t> counts_;  // (ny x nx)
  std::vector<int> touched_;      // cells with a count, to clear them
};

}  // namespace hipan
