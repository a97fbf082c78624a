#include "workloads.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <nlohmann/json.hpp>

#include "hipan/core/error.h"
#include "hipan/plan/task_sampler.h"
#include "hipan/world/maps.h"

namespace hipan::bench {

using nlohmann::json;

double median_seconds(const std::function<void()>& fn, int repeats) {
  fn();
  std::vector<double> t;
  for (int i = 0; i < std::max(1, repeats); ++i) {
    const auto start = std::chrono::steady_clock::now();
    fn();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

std::pair<Vec2, Vec2> far_corners(const Planner& planner) {
  const auto& comp = planner.components();
  const auto& st = planner.traversability().standing;
  std::map<int, int> sizes;
  for (size_t c = 0; c < comp.size(); ++c) if (comp[c] >= 0 && st[c]) sizes[comp[c]]++;
  int best = -1, best_size = 0;
  for (const auto& [id, n] : sizes) {
    if (n > best_size) best = id, best_size = n;
  }
  int lo = -1, hi = -1;
  double lo_v = 1e18, hi_v = -1e18;
  for (size_t c = 0; c < comp.size(); ++c) {
    if (comp[c] != best || !st[c]) continue;
    const Vec2 p = planner.cell_center(static_cast<int>(c));
    if (p.x() + p.y() < lo_v) lo_v = p.x() + p.y(), lo = static_cast<int>(c);
    if (p.x() + p.y() > hi_v) hi_v = p.x() + p.y(), hi = static_cast<int>(c);
  }
  return {planner.cell_center(lo), planner.cell_center(hi)};
}

json bench_world(int repeats) {
  const FamilyConfig family = load_family("complex-2");
  const uint64_t seed = family.benchmark_seed;
  World world;
  const double t_world = median_seconds([&] { world = generate_world(family, seed); }, repeats);
  const double t_maps = median_seconds([&] { WorldMaps::build(world); }, repeats);
  const WorldMaps maps = WorldMaps::build(world);
  const RobotShape shape;
  const double t_trav = median_seconds([&] { Traversability::build(maps, shape); }, repeats);
  const Traversability trav = Traversability::build(maps, shape);
  const double t_gvd = median_seconds([&] { Gvd::build(trav); }, repeats);
  const Planner planner(world);
  const auto [from, to] = far_corners(planner);
  PlannedPath path;
  const double t_path = median_seconds([&] { path = planner.shortest_path(from, to); }, repeats);
  PlannedPath gpath;
  const double t_gpath = median_seconds([&] { gpath = planner.gvd_path(from, to); }, repeats);
  TaskSamplerConfig tasks_config;  // 3 bands x 100 tasks
  // what `hipan world tasks` does: build the planner, then sample and measure l
  const double t_tasks = median_seconds(
      [&] {
        const Planner fresh(world);
        sample_tasks(fresh, tasks_config, 0);
      },
      std::max(1, repeats / 3));
  const double world_maps_ms = 1e3 * (t_world + t_maps);
  // targets from the foundation issue; a ratio <= 1 meets the target
  return {{"benchmark", "world"},
          {"family", "complex-2"},
          {"world_seed", seed},
          {"repeats", repeats},
          {"world_ms", 1e3 * t_world},
          {"maps_ms", 1e3 * t_maps},
          {"world_with_maps_ms", world_maps_ms},
          {"world_with_maps_target_ms", 50.0},
          {"world_with_maps_ratio_vs_target", world_maps_ms / 50.0},
          {"traversability_ms", 1e3 * t_trav},
          {"gvd_ms", 1e3 * t_gvd},
          {"gvd_target_ms", 30.0},
          {"gvd_ratio_vs_target", 1e3 * t_gvd / 30.0},
          {"shortest_path_ms", 1e3 * t_path},
          {"shortest_path_m", path.length},
          {"shortest_path_target_ms", 10.0},
          {"shortest_path_ratio_vs_target", 1e3 * t_path / 10.0},
          {"gvd_path_ms", 1e3 * t_gpath},
          {"tasks_300_s", t_tasks},
          {"tasks_300_target_s", 2.0},
          {"tasks_300_ratio_vs_target", t_tasks / 2.0}};
}

std::vector<std::string> bench_names() { return {"world"}; }

json run_bench(const std::string& name, int repeats) {
  if (name == "world") return bench_world(repeats);
  std::string known;
  for (const auto& n : bench_names()) known += (known.empty() ? "" : ", ") + n;
  throw UsageError("unknown benchmark '" + name + "' (known: " + known + ")");
}

}  // namespace hipan::bench
