// top-down world pictures: ground shading, boxes by kind with overhangs
// hatched and labelled with their gap, tasks, paths, the gvd, a scale bar
// and a legend.
#pragma once

#include <cairo.h>

#include <filesystem>
#include <string>
#include <vector>

#include "hipan/plan/gvd.h"
#include "hipan/plan/path.h"
#include "hipan/viz/canvas.h"
#include "hipan/world/tasks.h"
#include "hipan/world/world.h"

namespace hipan {

/// The colours every figure (and the 3D viewer, hipan view) gives a box's kind, the start, the
/// goal and a planned path.
Rgb kind_color(BoxKind k);
inline constexpr Rgb kStartColor{0.10, 0.65, 0.20};
inline constexpr Rgb kGoalColor{0.85, 0.10, 0.10};
inline constexpr Rgb kPathColor{0.05, 0.45, 0.95};

struct RenderOptions {
  int map_pixels{1000};  // the map's side in pixels
  const TaskSet* tasks{nullptr};
  std::vector<const PlannedPath*> paths;
  const Gvd* gvd{nullptr};
  std::string title;
};

/// A five-pointed star path centred at c (pixels), outer radius r.
void star(cairo_t* cr, Vec2 c, double r);
/// An arrow path at p (pixels) pointing along the world yaw, size in pixels.
void arrow(cairo_t* cr, Vec2 p, double yaw, double size);
/// Draws the map (ground, boxes) into canvas at its current view.
void draw_world(Canvas& canvas, const World& world);

void render_world_png(const World& world, const RenderOptions& options,
                      const std::filesystem::path& out);

}  // namespace hipan
