// posture-aware traversability. for each map cell and each of K heading
// classes (headings mod 180°), can the go1 stand there, with its centre
// anywhere in the cell and its heading anywhere in the class, in some
// reachable posture? the answer is conservative: every cell that any part
// of the body could touch is checked, against the map's clearance.
#pragma once

#include <cstdint>
#include <vector>

#include "hipan/robot/robot_shape.h"
#include "hipan/world/maps.h"

namespace hipan {

enum class Passage : uint8_t { kBlocked = 0, kFree = 1, kNeedsPosture = 2 };

struct TraversabilityConfig {
  int headings{16};  // heading classes over 180°
  std::vector<double> rolls{0.0, 0.25, -0.25, 0.5, -0.5, 0.75, -0.75, 1.0, -1.0};  // rad, tried in order
};

struct Traversability {
  int nx{0}, ny{0}, headings{0};
  double resolution{0.1};
  std::vector<Passage> passage;  // (headings x ny x nx)
  std::vector<float> height;     // (headings x ny x nx) the posture chosen where one is needed
  std::vector<float> roll;       // (headings x ny x nx)
  std::vector<uint8_t> standing;  // (ny x nx) 1 = the nominal posture fits at every heading

  static Traversability build(const WorldMaps& maps, const RobotShape& shape,
                              const TraversabilityConfig& config = {});

  size_t index(int k, int ix, int iy) const {
    return (static_cast<size_t>(k) * ny + iy) * nx + ix;
  }
  bool in_grid(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < nx && iy < ny; }
  bool passable(int k, int ix, int iy) const {
    return in_grid(ix, iy) && passage[index(k, ix, iy)] != Passage::kBlocked;
  }
  /// Passable at some heading.
  bool passable_any(int ix, int iy) const;
  /// The heading class of a direction (radians).
  int heading_class(double direction) const;
};

}  // namespace hipan
