// distance transforms and the generalized voronoi diagram (gvd) of the free
// space: a brushfire from every obstacle, labelled by obstacle component, and
// the cells where two fronts of different components meet.
#pragma once

#include <cstdint>
#include <vector>

#include "hipan/plan/traversability.h"

namespace hipan {

/// Exact euclidean distance (m) from each cell centre to the nearest cell
/// with mask != 0 (Felzenszwalb & Huttenlocher); +inf if there is none.
std::vector<float> euclidean_distance(const std::vector<uint8_t>& mask, int nx, int ny,
                                      double resolution);

struct GvdConfig {
  double min_clearance{0.0};  // m; voronoi cells closer than this to an obstacle are dropped
};

struct Gvd {
  int nx{0}, ny{0};
  double resolution{0.1};
  std::vector<uint8_t> obstacle;  // (ny x nx) 1 = blocked at every heading
  std::vector<float> distance;    // (ny x nx) brushfire distance to the nearest obstacle, m
  std::vector<int32_t> label;     // (ny x nx) component id of that obstacle (-1 = none)
  std::vector<uint8_t> voronoi;   // (ny x nx) 1 = on the diagram

  static Gvd build(const Traversability& trav, const GvdConfig& config = {});
  size_t index(int ix, int iy) const { return static_cast<size_t>(iy) * nx + ix; }
};

}  // namespace hipan
