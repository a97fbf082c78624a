#include "hipan/viz/world_render.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "hipan/viz/canvas.h"

namespace hipan {

namespace {

constexpr Rgb kWallColor{0.20, 0.20, 0.24};
constexpr Rgb kTileColor{0.42, 0.36, 0.30};
constexpr Rgb kBlockColor{0.55, 0.35, 0.20};
constexpr Rgb kTableColor{0.95, 0.55, 0.10};
constexpr Rgb kFloatingColor{0.60, 0.25, 0.80};
constexpr Rgb kPathColors[3] = {kPathColor, {0.05, 0.60, 0.45}, {0.95, 0.60, 0.05}};
constexpr Rgb kPostureColor{0.90, 0.10, 0.45};


// an overhang: something a robot can pass under (its bottom above the ground)
bool is_overhang(const World& w, const Box& b) {
  return b.bottom() > w.ground_height(b.center.x(), b.center.y()) + 0.05;
}

void box_path(Canvas& c, const Box& b) {
  const auto corners = b.corners();
  for (int i = 0; i < 4; ++i) {
    const Vec2 p = c.to_px(corners[i]);
    if (i == 0) cairo_move_to(c.cr(), p.x(), p.y());
    else cairo_line_to(c.cr(), p.x(), p.y());
  }
  cairo_close_path(c.cr());
}

void hatch(Canvas& c, const Box& b, double spacing_px, bool cross) {
  cairo_t* cr = c.cr();
  cairo_save(cr);
  box_path(c, b);
  cairo_clip(cr);
  const Vec2 p = c.to_px({b.center.x(), b.center.y()});
  const double r = (b.aabb_half().norm() + 0.1) * c.scale();
  for (double o = -2 * r; o <= 2 * r; o += spacing_px) {
    cairo_move_to(cr, p.x() + o - r, p.y() + r);
    cairo_line_to(cr, p.x() + o + r, p.y() - r);
    if (cross) {
      cairo_move_to(cr, p.x() + o - r, p.y() - r);
      cairo_line_to(cr, p.x() + o + r, p.y() + r);
    }
  }
  cairo_set_line_width(cr, 1.6);
  cairo_stroke(cr);
  cairo_restore(cr);
}

}  // namespace

Rgb kind_color(BoxKind k) {
  switch (k) {
    case BoxKind::kWall: return kWallColor;
    case BoxKind::kTile: return kTileColor;
    case BoxKind::kBlock: return kBlockColor;
    case BoxKind::kTable: return kTableColor;
    case BoxKind::kFloating: return kFloatingColor;
  }
  return kBlockColor;
}

void star(cairo_t* cr, Vec2 c, double r) {
  for (int i = 0; i < 10; ++i) {
    const double a = -kPi / 2 + i * kPi / 5;
    const double rr = i % 2 ? 0.42 * r : r;
    const double x = c.x() + rr * std::cos(a), y = c.y() + rr * std::sin(a);
    if (i == 0) cairo_move_to(cr, x, y);
    else cairo_line_to(cr, x, y);
  }
  cairo_close_path(cr);
}

// an arrow at p pointing along yaw (world), size in pixels
void arrow(cairo_t* cr, Vec2 p, double yaw, double size) {
  const Vec2 d(std::cos(yaw), -std::sin(yaw));  // pixel y runs down
  const Vec2 n(-d.y(), d.x());
  const Vec2 tip = p + d * size, back = p - d * (0.6 * size);
  cairo_move_to(cr, tip.x(), tip.y());
  cairo_line_to(cr, back.x() + n.x() * 0.55 * size, back.y() + n.y() * 0.55 * size);
  cairo_line_to(cr, p.x() - d.x() * 0.25 * size, p.y() - d.y() * 0.25 * size);
  cairo_line_to(cr, back.x() - n.x() * 0.55 * size, back.y() - n.y() * 0.55 * size);
  cairo_close_path(cr);
}

void draw_world(Canvas& c, const World& w) {
  cairo_t* cr = c.cr();
  // ground: a light ramp by height, with a hillshade from the north-west
  const Heightfield& hf = w.ground;
  const double lo = hf.min_height(), hi = std::max(hf.max_height(), lo + 0.02);
  for (int iy = 0; iy < hf.ny; ++iy) {
    for (int ix = 0; ix < hf.nx; ++ix) {
      const double h = hf.at(ix, iy);
      const double t = (h - lo) / (hi - lo);
      const double gx = hf.at(std::min(ix + 1, hf.nx - 1), iy) - hf.at(std::max(ix - 1, 0), iy);
      const double gy = hf.at(ix, std::min(iy + 1, hf.ny - 1)) - hf.at(ix, std::max(iy - 1, 0));
      const double shade = std::clamp(0.5 * (-gx + gy) / hf.resolution, -0.25, 0.25);
      const double base = 0.94 - 0.18 * t + shade;
      c.set_color({base, base * 0.98, base * 0.90});
      const Vec2 p = c.to_px({ix * hf.resolution, (iy + 1) * hf.resolution});
      cairo_rectangle(cr, p.x(), p.y(), hf.resolution * c.scale() + 0.6, hf.resolution * c.scale() + 0.6);
      cairo_fill(cr);
    }
  }
  // tile grid, faint
  c.set_color({0.75, 0.75, 0.72});
  cairo_set_line_width(cr, 0.5);
  for (double x = 0; x <= w.size.x() + 1e-9; x += 1.0) {
    const Vec2 a = c.to_px({x, 0}), b = c.to_px({x, w.size.y()});
    cairo_move_to(cr, a.x(), a.y());
    cairo_line_to(cr, b.x(), b.y());
  }
  for (double y = 0; y <= w.size.y() + 1e-9; y += 1.0) {
    const Vec2 a = c.to_px({0, y}), b = c.to_px({w.size.x(), y});
    cairo_move_to(cr, a.x(), a.y());
    cairo_line_to(cr, b.x(), b.y());
  }
  cairo_stroke(cr);
  // solid boxes first, then overhangs on top, hatched, with their gap written on
  for (int pass = 0; pass < 2; ++pass) {
    for (const Box& b : w.boxes) {
      const bool over = is_overhang(w, b);
      if (over != (pass == 1)) continue;
      const Rgb col = kind_color(b.kind);
      box_path(c, b);
      c.set_color(col, over ? 0.30 : 1.0);
      cairo_fill_preserve(cr);
      c.set_color(col);
      cairo_set_line_width(cr, over ? 2.0 : 1.0);
      cairo_stroke(cr);
      if (over) {
        c.set_color(col, 0.9);
        hatch(c, b, 7.0, b.kind == BoxKind::kFloating);
        const double gap = b.bottom() - w.ground_height(b.center.x(), b.center.y());
        const Vec2 p = c.to_px({b.center.x(), b.center.y()});
        const std::string label = fmt::format("{:.0f}", gap * 100);
        c.set_color({1, 1, 1}, 0.85);
        cairo_rectangle(cr, p.x() - 11, p.y() - 9, 22, 13);
        cairo_fill(cr);
        c.set_color({0.1, 0.1, 0.1});
        c.text(p.x() - 8, p.y() + 2, label, 11, true);
      }
    }
  }
  // border
  const Vec2 a = c.to_px({0, w.size.y()});
  c.set_color({0, 0, 0});
  cairo_set_line_width(cr, 2);
  cairo_rectangle(cr, a.x(), a.y(), w.size.x() * c.scale(), w.size.y() * c.scale());
  cairo_stroke(cr);
}

void render_world_png(const World& w, const RenderOptions& o, const std::filesystem::path& out) {
  const double margin = 40, legend_w = 300;
  const double ppm = o.map_pixels / std::max(w.size.x(), w.size.y());
  const int width = static_cast<int>(margin * 2 + w.size.x() * ppm + legend_w);
  const int height = static_cast<int>(margin * 2 + w.size.y() * ppm + 30);
  Canvas c(width, height);
  cairo_t* cr = c.cr();
  c.set_view(margin, margin + 20, ppm, w.size);
  c.set_color({0, 0, 0});
  c.text(margin, 34, o.title.empty() ? fmt::format("{} world, seed {}", w.family, w.seed) : o.title,
         20, true);
  draw_world(c, w);

  if (o.gvd) {
    c.set_color({0.0, 0.7, 0.8}, 0.8);
    for (int iy = 0; iy < o.gvd->ny; ++iy) {
      for (int ix = 0; ix < o.gvd->nx; ++ix) {
        if (!o.gvd->voronoi[o.gvd->index(ix, iy)]) continue;
        const Vec2 p = c.to_px({(ix + 0.5) * o.gvd->resolution, (iy + 0.5) * o.gvd->resolution});
        cairo_rectangle(cr, p.x() - 1, p.y() - 1, 2, 2);
      }
    }
    cairo_fill(cr);
  }
  if (o.tasks) {
    for (const NavTask& t : o.tasks->tasks) {
      const Vec2 s = c.to_px({t.start.x(), t.start.y()}), g = c.to_px({t.goal.x(), t.goal.y()});
      c.set_color({0.3, 0.3, 0.3}, 0.12);
      cairo_set_line_width(cr, 1);
      cairo_move_to(cr, s.x(), s.y());
      cairo_line_to(cr, g.x(), g.y());
      cairo_stroke(cr);
      c.set_color(kStartColor, 0.85);
      arrow(cr, s, t.start.z(), 7);
      cairo_fill(cr);
      c.set_color(kGoalColor, 0.85);
      star(cr, g, 5);
      cairo_fill(cr);
    }
  }
  for (size_t pi = 0; pi < o.paths.size(); ++pi) {
    const PlannedPath* p = o.paths[pi];
    if (!p || p->points.size() < 2) continue;
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    for (size_t i = 1; i < p->points.size(); ++i) {
      const bool posture = i - 1 < p->segments.size() && p->segments[i - 1].needs_posture;
      c.set_color(posture ? kPostureColor : kPathColors[pi % 3]);
      cairo_set_line_width(cr, posture ? 5 : 3.5);
      const Vec2 a = c.to_px(p->points[i - 1]), b = c.to_px(p->points[i]);
      cairo_move_to(cr, a.x(), a.y());
      cairo_line_to(cr, b.x(), b.y());
      cairo_stroke(cr);
    }
    const Vec2 s = c.to_px(p->points.front()), g = c.to_px(p->points.back());
    c.set_color(kStartColor);
    cairo_arc(cr, s.x(), s.y(), 8, 0, 2 * kPi);
    cairo_fill(cr);
    c.set_color(kGoalColor);
    star(cr, g, 12);
    cairo_fill(cr);
  }

  // scale bar: 2 m, under the map
  const Vec2 sb = c.to_px({0, 0});
  c.set_color({0, 0, 0});
  cairo_set_line_width(cr, 4);
  cairo_move_to(cr, sb.x(), sb.y() + 18);
  cairo_line_to(cr, sb.x() + 2 * ppm, sb.y() + 18);
  cairo_stroke(cr);
  c.text(sb.x() + 2 * ppm + 8, sb.y() + 23, "2 m", 14);
  c.text(sb.x() + 2 * ppm + 60, sb.y() + 23, "(grid: 1 m)", 12);

  // legend
  double lx = margin * 1.5 + w.size.x() * ppm, ly = margin + 40;
  c.set_color({0, 0, 0});
  c.text(lx, ly, "Legend", 16, true);
  ly += 26;
  struct Item {
    Rgb color;
    double alpha;
    const char* label;
    int hatch;  // 0 none, 1 single, 2 cross
  };
  const Item items[] = {{kWallColor, 1, "wall", 0},
                        {kTileColor, 1, "obstructed tile", 0},
                        {kBlockColor, 1, "block", 0},
                        {kTableColor, 0.3, "table (overhang)", 1},
                        {kFloatingColor, 0.3, "floating box (overhang)", 2}};
  for (const Item& it : items) {
    c.set_color(it.color, it.alpha);
    cairo_rectangle(cr, lx, ly - 13, 26, 16);
    cairo_fill(cr);
    c.set_color(it.color);
    cairo_set_line_width(cr, 1.5);
    cairo_rectangle(cr, lx, ly - 13, 26, 16);
    if (it.hatch) {
      for (int k = 0; k < 4; ++k) {
        cairo_move_to(cr, lx + k * 7, ly + 3);
        cairo_line_to(cr, lx + k * 7 + 6, ly - 13);
        if (it.hatch == 2) {
          cairo_move_to(cr, lx + k * 7, ly - 13);
          cairo_line_to(cr, lx + k * 7 + 6, ly + 3);
        }
      }
    }
    cairo_stroke(cr);
    c.set_color({0, 0, 0});
    c.text(lx + 36, ly, it.label, 14);
    ly += 26;
  }
  c.set_color({0, 0, 0});
  c.text(lx, ly, "overhang label: gap under it, cm", 12);
  ly += 16;
  c.text(lx, ly, "(a standing Go1 needs ~38 cm)", 12);
  ly += 28;
  if (o.tasks) {
    c.set_color(kStartColor);
    arrow(cr, {lx + 13, ly - 5}, 0, 9);
    cairo_fill(cr);
    c.set_color({0, 0, 0});
    c.text(lx + 36, ly, fmt::format("task start + yaw ({} tasks)", o.tasks->tasks.size()), 14);
    ly += 24;
    c.set_color(kGoalColor);
    star(cr, {lx + 13, ly - 5}, 7);
    cairo_fill(cr);
    c.set_color({0, 0, 0});
    c.text(lx + 36, ly, "task goal", 14);
    ly += 28;
  }
  if (!o.paths.empty()) {
    auto line_item = [&](const Rgb& color, double width, const char* label) {
      c.set_color(color);
      cairo_set_line_width(cr, width);
      cairo_move_to(cr, lx, ly - 5);
      cairo_line_to(cr, lx + 26, ly - 5);
      cairo_stroke(cr);
      c.set_color({0, 0, 0});
      c.text(lx + 36, ly, label, 14);
      ly += 24;
    };
    line_item(kPathColor, 3.5, "path, nominal posture");
    line_item(kPostureColor, 5, "path, crouch or tilt needed");
    for (size_t pi = 0; pi < o.paths.size(); ++pi) {
      if (!o.paths[pi]) continue;
      c.set_color(kPathColors[pi % 3]);
      cairo_rectangle(cr, lx + 4, ly - 9, 18, 8);
      cairo_fill(cr);
      c.set_color({0, 0, 0});
      const std::string name = o.paths[pi]->method.empty() ? "path" : o.paths[pi]->method;
      c.text(lx + 36, ly, fmt::format("{}: {:.2f} m", name, o.paths[pi]->length), 13);
      ly += 18;
    }
    ly += 10;
  }
  if (o.gvd) {
    c.set_color({0.0, 0.7, 0.8});
    cairo_rectangle(cr, lx + 10, ly - 8, 6, 6);
    cairo_fill(cr);
    c.set_color({0, 0, 0});
    c.text(lx + 36, ly, "generalized Voronoi diagram", 14);
  }
  c.save_png(out);
}

}  // namespace hipan
