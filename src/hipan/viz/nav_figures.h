// the navigation benchmark's figures: trajectories of several methods over
// the top-down world (the paper's Fig. 5) and box plots of collisions per
// episode by method and family (Fig. 7).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hipan/eval/evaluation.h"
#include "hipan/viz/canvas.h"
#include "hipan/world/world.h"

namespace hipan {

struct TrajectoryPanel {
  std::string title;  // e.g. the family and the task
  const World* world{nullptr};
  Vec2 start{0, 0}, goal{0, 0};
  double start_yaw{0};
  struct Run {
    std::string method;
    bool success{false};
    std::vector<TrajectorySample> samples;
  };
  std::vector<Run> runs;
};

/// A method's colour in every figure (and the 3D viewer): by its place in `methods`.
Rgb method_color(const std::vector<std::string>& methods, const std::string& m);

/// One panel per family side by side; heading arrows every 0.5 m, start and goal marked.
void render_trajectories_png(const std::vector<TrajectoryPanel>& panels, const std::filesystem::path& out);

/// Box plots (median, quartiles, 1.5 IQR whiskers) of collisions per episode, grouped by family,
/// one box per method, the mean labelled above each box.
void render_collisions_png(const std::vector<EpisodeRecord>& episodes, const std::filesystem::path& out);

}  // namespace hipan
