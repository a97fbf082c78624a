#include "hipan/eval/diagnostics.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "hipan/core/error.h"
#include "hipan/eval/evaluation.h"
#include "hipan/plan/path.h"
#include "hipan/plan/planner.h"

namespace hipan {

const std::array<const char*, kDetourBuckets>& detour_bucket_names() {
  static const std::array<const char*, kDetourBuckets> names{"<1.1", "1.1-1.3", "1.3-1.6", "1.6-2", ">2"};
  return names;
}

int detour_bucket(double ratio) {
  static const std::array<double, kDetourBuckets - 1> upper{1.1, 1.3, 1.6, 2.0};
  int b = 0;
  while (b < kDetourBuckets - 1 && ratio >= upper[b]) ++b;
  return b;
}

const char* timeout_kind_name(TimeoutKind k) {
  switch (k) {
    case TimeoutKind::kCircling: return "circling";
    case TimeoutKind::kPinned: return "pinned";
    case TimeoutKind::kWandering: return "wandering";
    case TimeoutKind::kNone: break;
  }
  return "";
}

TimeoutKind timeout_kind_from_name(const std::string& name) {
  for (TimeoutKind k : {TimeoutKind::kCircling, TimeoutKind::kPinned, TimeoutKind::kWandering}) {
    if (name == timeout_kind_name(k)) return k;
  }
  return TimeoutKind::kNone;
}

TimeoutKind classify_timeout(const std::vector<TrajectorySample>& traj) {
  if (traj.size() < 2) return TimeoutKind::kPinned;
  // the second half by time
  const float half = 0.5f * (traj.front().t + traj.back().t);
  Vec2 centre{0, 0};
  int n = 0;
  for (const auto& s : traj) {
    if (s.t >= half) centre += Vec2{s.x, s.y}, ++n;
  }
  centre /= std::max(n, 1);
  double farthest = 0, travelled = 0;
  const TrajectorySample* prev = nullptr;
  for (const auto& s : traj) {
    if (s.t < half) continue;
    farthest = std::max(farthest, (Vec2{s.x, s.y} - centre).norm());
    if (prev != nullptr) travelled += std::hypot(s.x - prev->x, s.y - prev->y);
    prev = &s;
  }
  if (farthest > kConfinedRadius) return TimeoutKind::kWandering;
  return travelled >= kCirclingPath ? TimeoutKind::kCircling : TimeoutKind::kPinned;
}

namespace {

struct Tally {
  std::array<int, kDetourBuckets> episodes{}, reached{};
  std::array<int, 4> timeouts{};  // by TimeoutKind
  std::map<std::string, int> falls;  // by cause ("unknown": a record from before the causes)
  std::vector<float> shoves;         // m/s, every collision's (physics tier)
  int total{0};
  void add(const EpisodeRecord& e) {
    ++total;
    if (e.tier == "physics") {  // the body tier's collisions carry no force
      for (const CollisionRecord& c : e.collision_log) shoves.push_back(c.shove);
    }
    ++timeouts[static_cast<int>(e.timeout_kind)];
    if (e.fell) ++falls[e.fall_cause.empty() ? "unknown" : e.fall_cause];
    if (e.straight_m <= 0) return;  // a record from before the diagnostics: its detour is not known
    const int b = detour_bucket(e.shortest_path_m / e.straight_m);
    ++episodes[b];
    reached[b] += e.success;
  }
  nlohmann::json json() const {
    nlohmann::json j, buckets = nlohmann::json::object();
    for (int b = 0; b < kDetourBuckets; ++b) {
      buckets[detour_bucket_names()[b]] = {{"episodes", episodes[b]},
                                           {"sr", episodes[b] > 0 ? 100.0 * reached[b] / episodes[b] : 0.0}};
    }
    j["sr_by_detour"] = buckets;
    nlohmann::json t = nlohmann::json::object();
    for (TimeoutKind k : {TimeoutKind::kCircling, TimeoutKind::kPinned, TimeoutKind::kWandering}) {
      t[timeout_kind_name(k)] = total > 0 ? 100.0 * timeouts[static_cast<int>(k)] / total : 0.0;
    }
    j["timeouts_percent"] = t;
    nlohmann::json f = nlohmann::json::object();
    for (const auto& [cause, n] : falls) f[cause] = total > 0 ? 100.0 * n / total : 0.0;
    j["falls_percent"] = f;
    if (!shoves.empty()) {
      j["collision_shoves"] = {{"events", shoves.size()},
                               {"median_mps", quantile(0.5)},
                               {"p90_mps", quantile(0.9)},
                               {"max_mps", quantile(1.0)}};
    }
    return j;
  }
  /// The q-quantile of the shoves (nearest rank); 0 without any.
  double quantile(double q) const {
    if (shoves.empty()) return 0.0;
    std::vector<float> v = shoves;
    const size_t k = std::min(v.size() - 1, static_cast<size_t>(std::ceil(q * v.size())) - (q > 0 ? 1 : 0));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
  }
  /// "0.21 / 0.55 (340)": median / p90 m/s (collisions); "–" without any.
  std::string shoves_text() const {
    return shoves.empty() ? "–" : fmt::format("{:.2f} / {:.2f} ({})", quantile(0.5), quantile(0.9), shoves.size());
  }
  /// "trunk_contact 3.0, roll 1.3" (% of episodes, the most first); "–" without falls.
  std::string falls_text() const {
    std::vector<std::pair<int, std::string>> v;
    for (const auto& [cause, n] : falls) v.emplace_back(-n, cause);
    std::sort(v.begin(), v.end());
    std::vector<std::string> parts;
    for (const auto& [n, cause] : v) parts.push_back(fmt::format("{} {:.1f}", cause, total > 0 ? -100.0 * n / total : 0.0));
    return parts.empty() ? "–" : fmt::format("{}", fmt::join(parts, ", "));
  }
};

std::string row_name(const EpisodeRecord& e) { return fmt::format("{} ({})", e.method, e.tier); }

}  // namespace

nlohmann::json diagnostics_json(const std::vector<EpisodeRecord>& episodes) {
  std::map<std::string, Tally> all;
  std::map<std::string, std::map<std::string, Tally>> by_family;
  for (const auto& e : episodes) all[row_name(e)].add(e), by_family[row_name(e)][e.family].add(e);
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [row, tally] : all) {
    j[row]["all"] = tally.json();
    for (const auto& [family, t] : by_family[row]) j[row][family] = t.json();
  }
  return j;
}

std::string diagnostics_table(const std::vector<EpisodeRecord>& episodes) {
  std::map<std::string, Tally> all;
  std::vector<std::string> order;
  for (const auto& e : episodes) {
    if (!all.count(row_name(e))) order.push_back(row_name(e));
    all[row_name(e)].add(e);
  }
  std::string md = "| method (tier) |";
  for (const char* b : detour_bucket_names()) md += fmt::format(" l/straight {} |", b);
  md += " time-outs: circling / pinned / wandering (% of episodes) | falls by cause (% of episodes) | a collision's "
        "shove, m/s: median / p90 (collisions) |\n|---|";
  for (int b = 0; b <= kDetourBuckets + 2; ++b) md += "---|";
  md += "\n";
  for (const std::string& row : order) {
    const Tally& t = all[row];
    md += "| " + row + " |";
    for (int b = 0; b < kDetourBuckets; ++b) {
      md += t.episodes[b] > 0 ? fmt::format(" {:.1f} ({}) |", 100.0 * t.reached[b] / t.episodes[b], t.episodes[b])
                              : std::string(" – |");
    }
    auto share = [&](TimeoutKind k) { return t.total > 0 ? 100.0 * t.timeouts[static_cast<int>(k)] / t.total : 0.0; };
    md += fmt::format(" {:.1f} / {:.1f} / {:.1f} | {} | {} |\n", share(TimeoutKind::kCircling), share(TimeoutKind::kPinned),
                      share(TimeoutKind::kWandering), t.falls_text(), t.shoves_text());
  }
  return md;
}

KnockHazard measure_knock_hazard(const std::vector<EpisodeRecord>& episodes, const KnockHazard& grid,
                                 int min_collisions) {
  require(!grid.speeds.empty() && !grid.heights.empty(), "knock hazard", "the grid needs speed and height edges");
  KnockHazard k = grid;
  const size_t rows = grid.speeds.size(), cols = grid.heights.size();
  std::vector<int> trials(rows * cols, 0), falls(rows * cols, 0);
  int physics = 0;
  for (const EpisodeRecord& e : episodes) {
    if (e.tier != "physics") continue;
    ++physics;
    int blamed = -1;  // the collision a fall is put down to: the last to begin within the window before it
    for (size_t c = 0; c < e.collision_log.size(); ++c) {
      const CollisionRecord& r = e.collision_log[c];
      ++trials[grid.cell(r.speed, r.height)];
      if (e.fell && r.t <= e.time_s && e.time_s - r.t <= grid.window) blamed = static_cast<int>(c);
    }
    if (blamed >= 0) {
      const CollisionRecord& r = e.collision_log[blamed];
      ++falls[grid.cell(r.speed, r.height)];
    }
  }
  if (physics == 0) throw Error("knock hazard: no physics-tier episodes (measure on `eval nav --tier physics` runs)");
  int all_trials = 0, all_falls = 0;
  for (size_t i = 0; i < trials.size(); ++i) all_trials += trials[i], all_falls += falls[i];
  const double overall = all_trials > 0 ? static_cast<double>(all_falls) / all_trials : 0.0;
  k.fall_probability.assign(rows * cols, overall);
  k.collisions = trials;
  for (size_t s = 0; s < rows; ++s) {
    int row_trials = 0, row_falls = 0;
    for (size_t h = 0; h < cols; ++h) row_trials += trials[s * cols + h], row_falls += falls[s * cols + h];
    const double row = row_trials >= min_collisions ? static_cast<double>(row_falls) / row_trials : overall;
    for (size_t h = 0; h < cols; ++h) {
      const int n = trials[s * cols + h];
      k.fall_probability[s * cols + h] = n >= min_collisions ? static_cast<double>(falls[s * cols + h]) / n : row;
    }
  }
  return k;
}

std::string knock_hazard_table(const KnockHazard& k) {
  std::string md = "| approach speed (m/s) |";
  for (size_t h = 0; h < k.heights.size(); ++h) {
    md += h + 1 < k.heights.size() ? fmt::format(" h {:.2f}–{:.2f} m |", k.heights[h], k.heights[h + 1])
                                   : fmt::format(" h ≥ {:.2f} m |", k.heights[h]);
  }
  md += "\n|---|";
  for (size_t h = 0; h < k.heights.size(); ++h) md += "---|";
  md += "\n";
  for (size_t s = 0; s < k.speeds.size(); ++s) {
    md += s + 1 < k.speeds.size() ? fmt::format("| {:.2f}–{:.2f} |", k.speeds[s], k.speeds[s + 1])
                                  : fmt::format("| ≥ {:.2f} |", k.speeds[s]);
    for (size_t h = 0; h < k.heights.size(); ++h) {
      const size_t i = s * k.heights.size() + h;
      md += fmt::format(" {:.1f} % ({}) |", 100.0 * k.fall_probability[i], i < k.collisions.size() ? k.collisions[i] : 0);
    }
    md += "\n";
  }
  return md;
}

std::vector<Vec2> guide_subgoals(const Planner& planner, const NavTask& task, double every) {
  const Vec2 from{task.start.x(), task.start.y()}, to{task.goal.x(), task.goal.y()};
  const PlannedPath path = planner.gvd_path(from, to);
  if (!path.found || path.points.size() < 2) return {to};
  std::vector<Vec2> subgoals = resample_path(path.points, every);
  if (subgoals.empty() || (subgoals.back() - to).norm() > 1e-9) subgoals.push_back(to);
  return subgoals;
}

}  // namespace hipan
