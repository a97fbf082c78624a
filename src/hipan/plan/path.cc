#include "hipan/plan/path.h"

#include <nlohmann/json.hpp>

#include "hipan/core/error.h"
#include "hipan/core/files.h"

namespace hipan {

using nlohmann::json;

double PlannedPath::polyline_length(const std::vector<Vec2>& points) {
  double len = 0;
  for (size_t i = 1; i < points.size(); ++i) len += (points[i] - points[i - 1]).norm();
  return len;
}

std::vector<Vec2> resample_path(const std::vector<Vec2>& points, double spacing) {
  require(spacing > 0, "resample_path", "spacing must be positive");
  std::vector<Vec2> out;
  if (points.empty()) return out;
  double next = spacing;  // arc length of the next sample
  double walked = 0;
  for (size_t i = 1; i < points.size(); ++i) {
    const Vec2 a = points[i - 1], b = points[i];
    const double len = (b - a).norm();
    while (len > 0 && next <= walked + len + 1e-12) {
      out.push_back(a + (b - a) * ((next - walked) / len));
      next += spacing;
    }
    walked += len;
  }
  if (out.empty() || (out.back() - points.back()).norm() > 1e-9) {
    // drop a sample that sits just before the end, then end at the last point
    if (!out.empty() && (out.back() - points.back()).norm() < 1e-6 * spacing) out.pop_back();
    out.push_back(points.back());
  }
  return out;
}

void save_path(const PlannedPath& p, const std::filesystem::path& file) {
  json pts = json::array(), segs = json::array();
  for (const Vec2& v : p.points) pts.push_back({v.x(), v.y()});
  for (const PathSegment& s : p.segments) {
    segs.push_back({{"needs_posture", s.needs_posture},
                    {"height", s.posture.height},
                    {"roll", s.posture.roll}});
  }
  write_json_atomic(file, {{"format", kPathFormat},
                           {"method", p.method},
                           {"found", p.found},
                           {"length_m", p.length},
                           {"points", pts},
                           {"segments", segs}});
}

PlannedPath load_path(const std::filesystem::path& file) {
  const json j = read_json(file);
  if (!j.is_object() || j.value("format", "") != kPathFormat) {
    throw Error(file.string() + ": field 'format': expected \"" + std::string(kPathFormat) + "\"");
  }
  PlannedPath p;
  p.found = j.value("found", false);
  p.method = j.value("method", "");
  p.length = j.value("length_m", 0.0);
  if (!j.contains("points") || !j["points"].is_array()) {
    throw Error(file.string() + ": field 'points': expected a list of [x, y]");
  }
  for (const auto& v : j["points"]) {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
      throw Error(file.string() + ": field 'points': expected a list of [x, y]");
    }
    p.points.emplace_back(v[0].get<double>(), v[1].get<double>());
  }
  if (j.contains("segments") && j["segments"].is_array()) {
    for (const auto& s : j["segments"]) {
      PathSegment seg;
      seg.needs_posture = s.value("needs_posture", false);
      seg.posture = {s.value("height", 0.3), s.value("roll", 0.0)};
      p.segments.push_back(seg);
    }
  }
  return p;
}

}  // namespace hipan
