// the 3D replay viewer's folder (hipan view, issue #22): one benchmark task of one world, and
// the episodes that several methods ran on it, written for a page that three.js draws in the
// browser. the folder works offline: index.html, viewer.js, three.js (vendored from npm, its
// version pinned in src/hipan/viz/web/package-lock.json), world.json (hipan-world/1, readable by
// every hipan command) and replay.json (the task, the planned path and each episode's
// trajectory, with the figures' colours).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hipan/eval/evaluation.h"
#include "hipan/sense/camera.h"
#include "hipan/world/world.h"

namespace hipan {

struct ReplayScene {
  const World* world{nullptr};
  std::string family;
  uint64_t world_seed{0}, run_seed{0};
  int task_id{0};
  Vec3 start{0, 0, 0};  // x, y, yaw
  Vec2 goal{0, 0};
  double shortest_path_m{0};
  std::vector<Vec2> path;     // the planner's path for the robot's reach (empty when none)
  CameraConfig camera;        // the depth camera's mount, for the first-person view
  struct Run {
    std::string method, tier, outcome;
    bool success{false};
    double time_s{0}, spl{0};
    int collisions{0};
    std::vector<TrajectorySample> samples;
  };
  std::vector<Run> runs;
};

/// replay.json's content (format hipan-replay/1; docs/navigation.md says what each field means).
nlohmann::json replay_json(const ReplayScene& scene);

/// The folder with the page's files (index.html, viewer.js) and its installed three.js
/// (node_modules, from scripts/setup); throws Error naming what is missing.
std::filesystem::path viewer_assets_dir();

/// Writes the viewer folder `out` from `scene`: built beside it and renamed into place, so a
/// failure leaves no folder. `out` must not exist, or be an earlier viewer folder (replaced).
void write_replay(const ReplayScene& scene, const std::filesystem::path& out);

}  // namespace hipan
