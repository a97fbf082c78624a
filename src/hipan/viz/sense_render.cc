#include "hipan/viz/sense_render.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "hipan/viz/canvas.h"

namespace hipan {

void write_depth_png(const float* img, int w, int h, const std::filesystem::path& out, int scale) {
  Canvas c(w * scale, h * scale);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double g = std::clamp(static_cast<double>(img[y * w + x]), 0.0, 1.0);
      c.set_color({g, g, g});
      cairo_rectangle(c.cr(), x * scale, y * scale, scale, scale);
      cairo_fill(c.cr());
    }
  }
  c.save_png(out);
}

namespace {

// blue (low) -> white (0) -> red (high)
Rgb diverging(double t) {
  t = std::clamp(t, -1.0, 1.0);
  if (t < 0) return {1 + t * 0.8, 1 + t * 0.6, 1.0};
  return {1.0, 1 - t * 0.7, 1 - t * 0.85};
}

}  // namespace

void write_local_maps_png(const LocalMapsConfig& cfg, const float* map3d, const float* map25d,
                          const std::string& title, const std::filesystem::path& out) {
  // both maps are drawn with forward (+x) up and left (+y) to the left, as seen from above
  const int cell25 = 18, cell3 = 12;
  const int nx25 = cfg.map25d_x.n, ny25 = cfg.map25d_y.n;
  const int nx3 = cfg.map3d_x.n, ny3 = cfg.map3d_y.n, nz3 = cfg.map3d_z.n;
  const int cols = 4, rows = (nz3 + cols - 1) / cols;
  const int left_w = ny25 * cell25 + 120, right_w = cols * (ny3 * cell3 + 18) + 20;
  const int height = std::max(nx25 * cell25 + 140, rows * (nx3 * cell3 + 30) + 120);
  Canvas c(left_w + right_w + 40, height);
  cairo_t* cr = c.cr();
  c.set_color({0, 0, 0});
  c.text(20, 28, title, 16, true);

  // M_2.5D
  const double x0 = 30, y0 = 70;
  c.text(x0, y0 - 12, fmt::format("M_2.5D elevation ({} x {}, 0.1 m), rel. to the ground under the robot", nx25, ny25), 12);
  for (int ix = 0; ix < nx25; ++ix) {
    for (int iy = 0; iy < ny25; ++iy) {
      const double v = map25d[ix * ny25 + iy] / cfg.elevation_clip;
      c.set_color(diverging(v));
      const double px = x0 + (ny25 - 1 - iy) * cell25, py = y0 + (nx25 - 1 - ix) * cell25;
      cairo_rectangle(cr, px, py, cell25 - 1, cell25 - 1);
      cairo_fill(cr);
    }
  }
  // the robot at the origin, heading up
  auto robot_marker = [&](double ox, double oy, double cell, const GridAxis& ax, const GridAxis& ay) {
    const double px = ox + (ay.n - 1 - (0 - ay.start) / ay.step) * cell + 0.5 * cell;
    const double py = oy + (ax.n - 1 - (0 - ax.start) / ax.step) * cell + 0.5 * cell;
    c.set_color({0.1, 0.7, 0.1});
    cairo_move_to(cr, px, py - cell);
    cairo_line_to(cr, px - 0.5 * cell, py + 0.5 * cell);
    cairo_line_to(cr, px + 0.5 * cell, py + 0.5 * cell);
    cairo_close_path(cr);
    cairo_fill(cr);
  };
  c.set_color({0.6, 0.6, 0.6});
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, x0 - 1, y0 - 1, ny25 * cell25 + 1, nx25 * cell25 + 1);
  cairo_stroke(cr);
  robot_marker(x0, y0, cell25, cfg.map25d_x, cfg.map25d_y);
  // colour bar
  const double bx = x0 + ny25 * cell25 + 20;
  for (int k = 0; k < 100; ++k) {
    c.set_color(diverging(1.0 - 2.0 * k / 99.0));
    cairo_rectangle(cr, bx, y0 + k * 3, 16, 3);
    cairo_fill(cr);
  }
  c.set_color({0, 0, 0});
  c.text(bx + 20, y0 + 8, fmt::format("+{:.1f} m", cfg.elevation_clip), 11);
  c.text(bx + 20, y0 + 152, "0", 11);
  c.text(bx + 20, y0 + 300, fmt::format("-{:.1f} m", cfg.elevation_clip), 11);
  c.text(x0, y0 + nx25 * cell25 + 18, "forward is up; the green arrow is the robot", 11);

  // M_3D: one panel per height layer
  const double rx = left_w + 20;
  c.text(rx, y0 - 12, fmt::format("M_3D occupancy ({} x {} x {}, 0.1 m), one panel per height", nx3, ny3, nz3), 12);
  for (int iz = 0; iz < nz3; ++iz) {
    const double px0 = rx + (iz % cols) * (ny3 * cell3 + 18);
    const double py0 = y0 + 14 + (iz / cols) * (nx3 * cell3 + 30);
    c.set_color({0, 0, 0});
    c.text(px0, py0 - 3, fmt::format("z = {:.2f} m", cfg.map3d_z.at(iz)), 10);
    for (int ix = 0; ix < nx3; ++ix) {
      for (int iy = 0; iy < ny3; ++iy) {
        const bool occ = map3d[(static_cast<size_t>(ix) * ny3 + iy) * nz3 + iz] > 0.5f;
        c.set_color(occ ? Rgb{0.25, 0.25, 0.3} : Rgb{0.93, 0.93, 0.90});
        cairo_rectangle(cr, px0 + (ny3 - 1 - iy) * cell3, py0 + (nx3 - 1 - ix) * cell3, cell3 - 1, cell3 - 1);
        cairo_fill(cr);
      }
    }
    robot_marker(px0, py0, cell3, cfg.map3d_x, cfg.map3d_y);
  }
  c.save_png(out);
}

}  // namespace hipan
