// navigation tasks: start-goal pairs with their shortest feasible path length
// (for SPL). file format "hipan-tasks/1" (docs/world-format.md).
#pragma once

#include <array>
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "hipan/core/math.h"

namespace hipan {

inline constexpr const char* kTasksFormat = "hipan-tasks/1";

struct NavTask {
  int id{0};
  std::array<double, 2> band{0, 0};  // euclidean start-goal distance band, m
  Vec3 start{Vec3::Zero()};          // x, y, yaw
  Vec3 goal{Vec3::Zero()};           // x, y, z (z: the ground under the goal)
  double shortest_path_m{0};         // shortest feasible path length l
};

struct TaskSet {
  std::string world_family;
  uint64_t world_seed{0};
  uint64_t seed{0};
  std::vector<NavTask> tasks;
};

void save_tasks(const TaskSet& tasks, const std::filesystem::path& path);
TaskSet load_tasks(const std::filesystem::path& path);
/// Validates every field; errors name `origin`, the field and the expected form.
TaskSet tasks_from_json(const nlohmann::json& j, const std::string& origin);

}  // namespace hipan
