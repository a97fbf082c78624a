// planned paths: a polyline with the posture each stretch needs, its length,
// resampling into sub-goals, and the path file ("hipan-path/1").
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hipan/core/math.h"
#include "hipan/robot/robot_shape.h"

namespace hipan {

inline constexpr const char* kPathFormat = "hipan-path/1";

struct PathSegment {
  bool needs_posture{false};
  Posture posture;  // the lowest the stretch needs (the nominal posture otherwise)
};

struct PlannedPath {
  bool found{false};
  std::string method;  // which search made it, e.g. "any-angle" or "gvd-astar"
  std::vector<Vec2> points;
  std::vector<PathSegment> segments;  // points.size() - 1
  double length{0};                   // m

  /// Length of the polyline.
  static double polyline_length(const std::vector<Vec2>& points);
};

/// Points every `spacing` metres along the polyline, ending exactly at its
/// last point (the path-guided curriculum's sub-goals, SPEC §5).
std::vector<Vec2> resample_path(const std::vector<Vec2>& points, double spacing);

void save_path(const PlannedPath& path, const std::filesystem::path& file);
PlannedPath load_path(const std::filesystem::path& file);

}  // namespace hipan
