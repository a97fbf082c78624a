#include "hipan/viz/nav_figures.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>

#include "hipan/viz/canvas.h"
#include "hipan/viz/world_render.h"

namespace hipan {

namespace {

const Rgb kMethodColors[] = {{0.85, 0.10, 0.10}, {0.10, 0.35, 0.90}, {0.10, 0.60, 0.25}, {0.95, 0.55, 0.05},
                             {0.55, 0.20, 0.75}, {0.10, 0.65, 0.70}, {0.50, 0.50, 0.50}};

std::vector<std::string> methods_of_panels(const std::vector<TrajectoryPanel>& panels) {
  std::vector<std::string> m;
  for (const auto& p : panels) {
    for (const auto& r : p.runs) {
      if (std::find(m.begin(), m.end(), r.method) == m.end()) m.push_back(r.method);
    }
  }
  return m;
}

}  // namespace

Rgb method_color(const std::vector<std::string>& methods, const std::string& m) {
  const auto it = std::find(methods.begin(), methods.end(), m);
  const size_t i = it == methods.end() ? 0 : static_cast<size_t>(it - methods.begin());
  return kMethodColors[i % (sizeof(kMethodColors) / sizeof(kMethodColors[0]))];
}


void render_trajectories_png(const std::vector<TrajectoryPanel>& panels, const std::filesystem::path& out) {
  const int side = 700, pad = 20, head = 40, legend = 50;
  const int n = std::max<int>(1, static_cast<int>(panels.size()));
  Canvas c(n * (side + pad) + pad, side + head + legend + pad);
  cairo_t* cr = c.cr();
  c.set_color({1, 1, 1});
  cairo_paint(cr);
  const auto methods = methods_of_panels(panels);
  for (int k = 0; k < static_cast<int>(panels.size()); ++k) {
    const TrajectoryPanel& p = panels[k];
    const double left = pad + k * (side + pad), top = head;
    const double ppm = side / std::max(p.world->size.x(), p.world->size.y());
    c.set_view(left, top, ppm, p.world->size);
    draw_world(c, *p.world);
    c.set_color({0, 0, 0});
    c.text(left, top - 12, p.title, 16, true);
    for (const auto& run : p.runs) {
      const Rgb col = method_color(methods, run.method);
      c.set_color(col, 0.9);
      cairo_set_line_width(cr, 2.5);
      for (size_t i = 0; i < run.samples.size(); ++i) {
        const Vec2 q = c.to_px({run.samples[i].x, run.samples[i].y});
        if (i == 0) cairo_move_to(cr, q.x(), q.y());
        else cairo_line_to(cr, q.x(), q.y());
      }
      cairo_stroke(cr);
      // heading arrows every 0.5 m of travel
      double since = 0.5;
      for (size_t i = 1; i < run.samples.size(); ++i) {
        since += std::hypot(run.samples[i].x - run.samples[i - 1].x, run.samples[i].y - run.samples[i - 1].y);
        if (since < 0.5) continue;
        since = 0;
        arrow(cr, c.to_px({run.samples[i].x, run.samples[i].y}), run.samples[i].yaw, 7);
        cairo_fill(cr);
      }
      if (!run.samples.empty() && !run.success) {
        // a cross where a failed run ended
        const Vec2 e = c.to_px({run.samples.back().x, run.samples.back().y});
        cairo_set_line_width(cr, 3);
        cairo_move_to(cr, e.x() - 7, e.y() - 7), cairo_line_to(cr, e.x() + 7, e.y() + 7);
        cairo_move_to(cr, e.x() + 7, e.y() - 7), cairo_line_to(cr, e.x() - 7, e.y() + 7);
        cairo_stroke(cr);
      }
    }
    // start (a green disc with its heading) and goal (a red star)
    const Vec2 s = c.to_px(p.start), g = c.to_px(p.goal);
    c.set_color({0.1, 0.65, 0.2});
    cairo_arc(cr, s.x(), s.y(), 8, 0, 2 * kPi);
    cairo_fill(cr);
    arrow(cr, s, p.start_yaw, 12);
    cairo_fill(cr);
    c.set_color({0.85, 0.1, 0.1});
    star(cr, g, 13);
    cairo_fill_preserve(cr);
    c.set_color({0, 0, 0});
    cairo_set_line_width(cr, 1);
    cairo_stroke(cr);
  }
  // legend: one swatch per method
  double x = pad;
  const double y = head + side + 30;
  for (const auto& m : methods) {
    c.set_color(method_color(methods, m));
    cairo_rectangle(cr, x, y - 12, 28, 6);
    cairo_fill(cr);
    c.set_color({0, 0, 0});
    c.text(x + 34, y - 4, m, 15);
    x += 60 + 9.0 * m.size();
  }
  c.set_color({0.3, 0.3, 0.3});
  // the key on a line of its own: beside many methods' names it ran off a single panel
  c.text(pad, y + 18, "arrows: heading every 0.5 m   x: a failed run's end   disc: start   star: goal", 13);
  c.save_png(out);
}

void render_collisions_png(const std::vector<EpisodeRecord>& episodes, const std::filesystem::path& out) {
  std::vector<std::string> families, methods;
  const std::vector<std::string> order{"corridor", "room", "complex-1", "complex-2"};
  for (const auto& f : order) {
    for (const auto& e : episodes) {
      if (e.family == f) {
        families.push_back(f);
        break;
      }
    }
  }
  for (const auto& e : episodes) {
    if (std::find(families.begin(), families.end(), e.family) == families.end()) families.push_back(e.family);
    if (std::find(methods.begin(), methods.end(), e.method) == methods.end()) methods.push_back(e.method);
  }
  std::map<std::pair<std::string, std::string>, std::vector<double>> data;
  double ymax = 1;
  for (const auto& e : episodes) {
    data[{e.family, e.method}].push_back(e.collisions);
    ymax = std::max(ymax, static_cast<double>(e.collisions));
  }
  const int W = 260 * std::max<size_t>(1, families.size()) + 120, H = 520;
  const double left = 80, right = 30, top = 50, bottom = 90;
  Canvas c(W, H);
  cairo_t* cr = c.cr();
  c.set_color({1, 1, 1});
  cairo_paint(cr);
  // a 95th-percentile-ish top keeps boxes readable when a few episodes pile up collisions
  std::vector<double> all;
  for (const auto& [k, v] : data) all.insert(all.end(), v.begin(), v.end());
  std::sort(all.begin(), all.end());
  const double y_top = std::max(2.0, std::ceil(all.empty() ? 1.0 : 1.15 * all[static_cast<size_t>(0.98 * (all.size() - 1))]));
  auto ypx = [&](double v) { return top + (H - top - bottom) * (1 - std::min(v, y_top) / y_top); };
  c.set_color({0, 0, 0});
  std::vector<std::string> tiers;
  for (const auto& e : episodes) {
    if (std::find(tiers.begin(), tiers.end(), e.tier) == tiers.end()) tiers.push_back(e.tier);
  }
  std::string tier_names;
  for (const auto& t : tiers) tier_names += (tier_names.empty() ? "" : " + ") + t;
  c.text(left, 30,
         "collisions per episode, " + tier_names + " tier (box: quartiles, line: median, whiskers: 1.5 IQR, label: mean)",
         15, true);
  cairo_set_line_width(cr, 1);
  for (int t = 0; t <= 5; ++t) {
    const double v = y_top * t / 5, y = ypx(v);
    c.set_color({0.85, 0.85, 0.85});
    cairo_move_to(cr, left, y), cairo_line_to(cr, W - right, y);
    cairo_stroke(cr);
    c.set_color({0, 0, 0});
    c.text(left - 40, y + 4, fmt::format("{:.1f}", v), 12);
  }
  const double group_w = (W - left - right) / std::max<size_t>(1, families.size());
  for (size_t fi = 0; fi < families.size(); ++fi) {
    const double gx = left + fi * group_w;
    c.set_color({0, 0, 0});
    c.text(gx + group_w / 2 - 30, H - bottom + 50, families[fi], 15, true);
    const double bw = group_w / (methods.size() + 1);
    for (size_t mi = 0; mi < methods.size(); ++mi) {
      auto it = data.find({families[fi], methods[mi]});
      if (it == data.end() || it->second.empty()) continue;
      std::vector<double> v = it->second;
      std::sort(v.begin(), v.end());
      auto q = [&](double p) {
        const double at = p * (v.size() - 1);
        const size_t lo = static_cast<size_t>(std::floor(at)), hi = std::min(v.size() - 1, lo + 1);
        return v[lo] + (at - lo) * (v[hi] - v[lo]);
      };
      const double q1 = q(0.25), med = q(0.5), q3 = q(0.75), iqr = q3 - q1;
      double wlo = v.front(), whi = v.back();
      for (double x : v) {
        if (x >= q1 - 1.5 * iqr) {
          wlo = x;
          break;
        }
      }
      for (auto r = v.rbegin(); r != v.rend(); ++r) {
        if (*r <= q3 + 1.5 * iqr) {
          whi = *r;
          break;
        }
      }
      double mean = 0;
      for (double x : v) mean += x;
      mean /= v.size();
      const double x0 = gx + bw * (mi + 0.5), x1 = x0 + 0.8 * bw, xm = 0.5 * (x0 + x1);
      const Rgb col = method_color(methods, methods[mi]);
      c.set_color(col, 0.35);
      cairo_rectangle(cr, x0, ypx(q3), x1 - x0, std::max(1.0, ypx(q1) - ypx(q3)));
      cairo_fill(cr);
      c.set_color(col);
      cairo_set_line_width(cr, 1.5);
      cairo_rectangle(cr, x0, ypx(q3), x1 - x0, std::max(1.0, ypx(q1) - ypx(q3)));
      cairo_stroke(cr);
      cairo_set_line_width(cr, 3);
      cairo_move_to(cr, x0, ypx(med)), cairo_line_to(cr, x1, ypx(med));
      cairo_stroke(cr);
      cairo_set_line_width(cr, 1.5);
      cairo_move_to(cr, xm, ypx(q3)), cairo_line_to(cr, xm, ypx(whi));
      cairo_move_to(cr, xm, ypx(q1)), cairo_line_to(cr, xm, ypx(wlo));
      cairo_move_to(cr, xm - 6, ypx(whi)), cairo_line_to(cr, xm + 6, ypx(whi));
      cairo_move_to(cr, xm - 6, ypx(wlo)), cairo_line_to(cr, xm + 6, ypx(wlo));
      cairo_stroke(cr);
      c.set_color({0, 0, 0});
      c.text(x0, ypx(whi) - 8, fmt::format("{:.2f}", mean), 12, true);
    }
  }
  // legend
  double x = left;
  for (const auto& m : methods) {
    c.set_color(method_color(methods, m), 0.8);
    cairo_rectangle(cr, x, H - 30, 20, 12);
    cairo_fill(cr);
    c.set_color({0, 0, 0});
    c.text(x + 26, H - 20, m, 14);
    x += 50 + 9.0 * m.size();
  }
  c.save_png(out);
}

}  // namespace hipan
