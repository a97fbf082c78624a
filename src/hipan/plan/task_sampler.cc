#include "hipan/plan/task_sampler.h"

#include <cmath>
#include <fmt/format.h>

#include "hipan/core/error.h"
#include "hipan/core/parallel.h"
#include "hipan/core/rng.h"
#include "hipan/world/family.h"

namespace hipan {

TaskSamplerConfig TaskSamplerConfig::from_config(const ConfigReader& c) {
  TaskSamplerConfig t;
  std::vector<double> fallback{t.bands.front()[0]};
  for (const auto& b : t.bands) fallback.push_back(b[1]);
  const std::vector<double> edges = c.get_doubles("band_edges", fallback);
  bool increasing = edges.size() >= 2 && edges[0] > 0;
  for (size_t k = 1; k < edges.size(); ++k) increasing = increasing && edges[k] > edges[k - 1];
  if (!increasing) c.fail("band_edges", "two or more increasing positive distances in metres");
  t.bands.clear();
  for (size_t k = 1; k < edges.size(); ++k) t.bands.push_back({edges[k - 1], edges[k]});
  t.per_band = static_cast<int>(c.get_int("per_band", t.per_band));
  if (t.per_band < 1) c.fail("per_band", "a positive count of tasks per band");
  t.max_tries = static_cast<int>(c.get_int("max_tries", t.max_tries));
  if (t.max_tries < 1) c.fail("max_tries", "a positive count of draws");
  c.check_unknown();
  return t;
}

TaskSamplerConfig TaskSamplerConfig::benchmark() {
  return from_config(ConfigReader::load(config_dir() / "nav" / "tasks.yaml"));
}

TaskSet sample_tasks(const Planner& planner, const TaskSamplerConfig& config, uint64_t seed) {
  const Traversability& trav = planner.traversability();
  const std::vector<int>& comp = planner.components();
  const std::vector<int> standing = planner.standing_cells();
  if (standing.empty()) throw Error("task sampling: the world has no free standing place");
  const double res = trav.resolution;

  TaskSet set;
  set.world_family = planner.world().family;
  set.world_seed = planner.world().seed;
  set.seed = seed;
  // draws are sequential and cheap; the path lengths are computed in parallel after
  for (size_t bi = 0; bi < config.bands.size(); ++bi) {
    const auto band = config.bands[bi];
    Rng rng(seed, bi);
    int made = 0, tries = 0;
    while (made < config.per_band) {
      if (++tries > config.max_tries) {
        throw Error(fmt::format("task sampling: only {} of {} start-goal pairs found in band "
                                "[{}, {}] m after {} draws",
                                made, config.per_band, band[0], band[1], config.max_tries));
      }
      const int s = standing[rng.uniform_int(standing.size())];
      const int g = standing[rng.uniform_int(standing.size())];
      if (comp[s] != comp[g]) continue;
      // a uniform point inside each cell, so tasks do not sit on the grid
      const Vec2 start = planner.cell_center(s) + Vec2(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)) * res;
      const Vec2 goal = planner.cell_center(g) + Vec2(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)) * res;
      const double d = (goal - start).norm();
      if (d < band[0] || d > band[1]) continue;
      NavTask t;
      t.id = static_cast<int>(set.tasks.size());
      t.band = band;
      t.start = {start.x(), start.y(), rng.uniform(-kPi, kPi)};
      t.goal = {goal.x(), goal.y(), planner.world().ground_height(goal.x(), goal.y())};
      set.tasks.push_back(t);
      ++made;
    }
  }
  std::vector<uint8_t> ok(set.tasks.size(), 0);
  parallel_for(static_cast<int64_t>(set.tasks.size()), [&](int64_t i) {
    NavTask& t = set.tasks[i];
    const PlannedPath p = planner.shortest_path({t.start.x(), t.start.y()}, {t.goal.x(), t.goal.y()});
    ok[i] = p.found;
    t.shortest_path_m = p.length;
  });
  for (size_t i = 0; i < ok.size(); ++i) {
    if (!ok[i]) throw Error(fmt::format("task sampling: task {} has no path (planner disagreement)", i));
  }
  return set;
}

int generate_task_world(const FamilyConfig& family, uint64_t seed, const PlannerConfig& planner_config,
                        const TaskSamplerConfig& config, uint64_t sample_seed, World& world,
                        std::unique_ptr<Planner>& planner, TaskSet& tasks, int max_attempts) {
  std::string shortfall;
  for (int attempt = 0; attempt < max_attempts; ++attempt) {
    planner.reset();  // before the world it refers to changes
    world = generate_world(family, seed, attempt);
    planner = std::make_unique<Planner>(world, planner_config);
    try {
      tasks = sample_tasks(*planner, config, sample_seed);
      return attempt;
    } catch (const Error& e) {
      shortfall = e.what();
    }
  }
  throw Error(fmt::format("world '{}' seed {}: {} placement draws, none yields the tasks (the last: {})", family.name,
                          seed, max_attempts, shortfall));
}

}  // namespace hipan
