// start-goal sampling for the navigation benchmark (SPEC §2, §7): per
// euclidean distance band, a standing start with a yaw, a standing goal, a
// feasible path between them, and its shortest feasible length l.
#pragma once

#include <array>
#include <vector>

#include "hipan/core/config.h"
#include "hipan/plan/planner.h"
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

}  // namespace hipan
