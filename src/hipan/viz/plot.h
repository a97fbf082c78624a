// line plots with cairo: axes, ticks, labels and units. `hipan plot` draws a
// run's learning curves from its metrics.csv.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hipan {

class Canvas;

struct Series {
  std::string label;
  std::vector<double> x, y;
  bool points{false};  // dots instead of a line (scatter plots)
};

struct Panel {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  bool log_y{false};
};

/// Draws a panel into the rectangle (left, top, width, height) of the canvas.
void draw_panel(Canvas& canvas, const Panel& panel, double left, double top, double width, double height);

/// A grid of panels, `columns` wide, as a png.
void write_panels_png(const std::vector<Panel>& panels, int columns, const std::string& title,
                      const std::filesystem::path& out);

/// Learning curves of a training run directory (DIR/metrics.csv) as a png.
void plot_training_run(const std::filesystem::path& run_dir, const std::filesystem::path& out);

}  // namespace hipan
