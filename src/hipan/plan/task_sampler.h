// start-goal sampling for the navigation benchmark (SPEC §2, §7): per
// euclidean distance band, a standing start with a yaw, a standing goal, a
// feasible path between them, and its shortest feasible length l.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "hipan/core/config.h"
#include "hipan/plan/planner.h"
#include "hipan/world/family.h"
#include "hipan/world/tasks.h"

namespace hipan {

struct TaskSamplerConfig {
  std::vector<std::array<double, 2>> bands{{5, 10}, {10, 20}, {20, 30}};  // m (SPEC §2)
  int per_band{100};                                                      // SPEC §2
  int max_tries{200000};  // draws per band before giving up
  /// band_edges (increasing: contiguous bands between them), per_band, max_tries; unknown keys refused.
  static TaskSamplerConfig from_config(const ConfigReader& c);
  /// The benchmark's: configs/nav/tasks.yaml (equal to the defaults above; a test holds them so).
  static TaskSamplerConfig benchmark();
};

/// Samples tasks; throws Error if a band cannot be filled.
TaskSet sample_tasks(const Planner& planner, const TaskSamplerConfig& config, uint64_t seed);

/// A family's world at `seed` that yields its tasks (issue #44: every family, every seed). The rule:
/// the world's first obstacle placement (attempt 0) unless its free space cannot fill every band of
/// `config` (sampled with `sample_seed`), then the placement drawn again (attempt 1, 2, ...; the
/// tiles and the ground stay), up to `max_attempts` draws, after which the last shortfall is the
/// error. Fills `world` (kept where it is: `planner` refers to it), its planner and its tasks;
/// returns the attempt, which the world records (World::attempt).
int generate_task_world(const FamilyConfig& family, uint64_t seed, const PlannerConfig& planner_config,
                        const TaskSamplerConfig& config, uint64_t sample_seed, World& world,
                        std::unique_ptr<Planner>& planner, TaskSet& tasks, int max_attempts = 8);

}  // namespace hipan
