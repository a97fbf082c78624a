#include "hipan/viz/plot.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <sstream>

#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/viz/canvas.h"

namespace hipan {

namespace {

// eight distinguishable line colours (a step-response panel has six series)
constexpr int kNumLineColors = 8;
constexpr Rgb kLineColors[kNumLineColors] = {{0.10, 0.40, 0.85}, {0.85, 0.30, 0.10}, {0.10, 0.60, 0.30},
                                             {0.55, 0.25, 0.70}, {0.80, 0.10, 0.45}, {0.05, 0.65, 0.75},
                                             {0.60, 0.55, 0.05}, {0.45, 0.30, 0.20}};

// series past the eighth repeat the colours dashed (a reward panel has thirteen)
void set_dash(cairo_t* cr, size_t series) {
  const double dash[2] = {5, 3};
  if (series >= kNumLineColors) cairo_set_dash(cr, dash, 2, 0);
  else cairo_set_dash(cr, nullptr, 0, 0);
}

// about five round tick values covering [lo, hi]
std::vector<double> ticks(double lo, double hi) {
  const double span = hi - lo;
  const double raw = span / 5;
  const double mag = std::pow(10, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (raw <= m * mag) {
      step = m * mag;
      break;
    }
  }
  std::vector<double> t;
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * span; v += step) t.push_back(std::abs(v) < 1e-12 * step ? 0 : v);
  return t;
}

std::string tick_label(double v) {
  const double a = std::abs(v);
  if (a >= 1e6) return fmt::format("{:.3g}M", v / 1e6);
  if (a >= 1e3) return fmt::format("{:.3g}k", v / 1e3);
  if (a != 0 && a < 1e-3) return fmt::format("{:.0e}", v);
  return fmt::format("{:.4g}", v);
}

// the largest font size in [smallest, size] at which s fits in width pixels
double fitted_size(Canvas& c, const std::string& s, double size, double smallest, bool bold, double width) {
  while (size > smallest && c.text_width(s, size, bold) > width) size -= 0.5;
  return size;
}

}  // namespace

void draw_panel(Canvas& c, const Panel& p, double left, double top, double width, double height) {
  cairo_t* cr = c.cr();
  const double ml = 64, mr = 12, mt = 26, mb = 42;
  const double x0 = left + ml, x1 = left + width - mr, y0 = top + mt, y1 = top + height - mb;
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  auto ty = [&](double v) { return p.log_y ? std::log10(std::max(v, 1e-12)) : v; };
  for (const auto& s : p.series) {
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.y[i])) continue;
      xmin = std::min(xmin, s.x[i]), xmax = std::max(xmax, s.x[i]);
      ymin = std::min(ymin, ty(s.y[i])), ymax = std::max(ymax, ty(s.y[i]));
    }
  }
  c.set_color({0, 0, 0});
  c.text(x0, top + 17, p.title, fitted_size(c, p.title, 13, 9, true, left + width - x0 - 4), true);
  if (xmin > xmax) {
    c.text(x0, (y0 + y1) / 2, "no data", 12);
    return;
  }
  if (xmax - xmin < 1e-12) xmax = xmin + 1;
  if (ymax - ymin < 1e-12) ymin -= 0.5, ymax += 0.5;
  const double pad = 0.05 * (ymax - ymin);
  ymin -= pad, ymax += pad;
  auto px = [&](double x) { return x0 + (x - xmin) / (xmax - xmin) * (x1 - x0); };
  auto py = [&](double y) { return y1 - (ty(y) - ymin) / (ymax - ymin) * (y1 - y0); };
  // frame, grid and ticks
  cairo_set_line_width(cr, 1);
  for (double t : ticks(xmin, xmax)) {
    c.set_color({0.88, 0.88, 0.88});
    cairo_move_to(cr, px(t), y0);
    cairo_line_to(cr, px(t), y1);
    cairo_stroke(cr);
    c.set_color({0.2, 0.2, 0.2});
    c.text(px(t) - 10, y1 + 14, tick_label(t), 10);
  }
  for (double t : ticks(ymin, ymax)) {
    const double yy = y1 - (t - ymin) / (ymax - ymin) * (y1 - y0);
    c.set_color({0.88, 0.88, 0.88});
    cairo_move_to(cr, x0, yy);
    cairo_line_to(cr, x1, yy);
    cairo_stroke(cr);
    c.set_color({0.2, 0.2, 0.2});
    // right-aligned against the frame
    const std::string label = p.log_y ? tick_label(std::pow(10, t)) : tick_label(t);
    c.text(x0 - 5 - c.text_width(label, 10), yy + 4, label, 10);
  }
  c.set_color({0, 0, 0});
  cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
  cairo_stroke(cr);
  c.text((x0 + x1) / 2 - 3.0 * p.x_label.size(), y1 + 32, p.x_label, 11);
  cairo_save(cr);
  cairo_move_to(cr, left + 10, (y0 + y1) / 2 + 3.0 * p.y_label.size());
  cairo_rotate(cr, -kPi / 2);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 11);
  cairo_show_text(cr, p.y_label.c_str());
  cairo_restore(cr);
  // the lines, clipped to the frame
  cairo_save(cr);
  cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
  cairo_clip(cr);
  for (size_t k = 0; k < p.series.size(); ++k) {
    const Series& s = p.series[k];
    c.set_color(kLineColors[k % kNumLineColors]);
    cairo_set_line_width(cr, 1.6);
    set_dash(cr, k);
    bool started = false;
    for (size_t i = 0; i < s.x.size() && s.points; ++i) {
      if (!std::isfinite(s.y[i])) continue;
      cairo_new_sub_path(cr);
      cairo_arc(cr, px(s.x[i]), py(s.y[i]), 2.2, 0, 2 * kPi);
      cairo_fill(cr);
    }
    for (size_t i = 0; i < s.x.size() && !s.points; ++i) {
      if (!std::isfinite(s.y[i])) continue;
      if (!started) cairo_move_to(cr, px(s.x[i]), py(s.y[i]));
      else cairo_line_to(cr, px(s.x[i]), py(s.y[i]));
      started = true;
    }
    cairo_stroke(cr);
  }
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_restore(cr);
  if (p.series.size() < 2) return;
  // the legend: a swatch and a label a line, on a translucent box in the corner that covers the
  // fewest data points
  const double row = 13, swatch = 14;
  double label_w = 0;
  for (const Series& s : p.series) label_w = std::max(label_w, c.text_width(s.label, 10));
  const double box_w = std::min(swatch + 6 + label_w + 8, x1 - x0), box_h = row * p.series.size() + 6;
  const double lefts[2] = {x0 + 2, x1 - 2 - box_w}, tops[2] = {y0 + 2, y1 - 2 - box_h};
  double best_left = lefts[1], best_top = tops[0];
  size_t fewest = SIZE_MAX;
  for (double bt : tops) {
    for (double bl : {lefts[1], lefts[0]}) {  // top right first, on a tie
      size_t covered = 0;
      for (const Series& s : p.series) {
        for (size_t i = 0; i < s.x.size(); ++i) {
          if (!std::isfinite(s.y[i])) continue;
          const double u = px(s.x[i]), v = py(s.y[i]);
          covered += u >= bl && u <= bl + box_w && v >= bt && v <= bt + box_h;
        }
      }
      if (covered < fewest) fewest = covered, best_left = bl, best_top = bt;
    }
  }
  c.set_color({1, 1, 1}, 0.85);
  cairo_rectangle(cr, best_left, best_top, box_w, box_h);
  cairo_fill(cr);
  for (size_t k = 0; k < p.series.size(); ++k) {
    const double yy = best_top + 3 + row * (k + 0.5);
    c.set_color(kLineColors[k % kNumLineColors]);
    cairo_set_line_width(cr, 2);
    set_dash(cr, k);
    cairo_move_to(cr, best_left + 4, yy);
    cairo_line_to(cr, best_left + 4 + swatch, yy);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    c.text(best_left + 4 + swatch + 4, yy + 3.5, p.series[k].label, 10);
  }
}

void write_panels_png(const std::vector<Panel>& panels, int columns, const std::string& title,
                      const std::filesystem::path& out) {
  const int w = 420, h = 280;
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  Canvas c(columns * w + 20, rows * h + 50);
  c.set_color({0, 0, 0});
  c.text(14, 28, title, 17, true);
  for (size_t i = 0; i < panels.size(); ++i) {
    draw_panel(c, panels[i], 10 + (i % columns) * w, 40 + (i / columns) * h, w, h);
  }
  c.save_png(out);
}

void plot_training_run(const std::filesystem::path& dir, const std::filesystem::path& out) {
  const std::string text = read_file(dir / "metrics.csv");
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> columns;
  {
    std::stringstream ss(line);
    std::string col;
    while (std::getline(ss, col, ',')) columns.push_back(col);
  }
  std::map<std::string, std::vector<double>> data;
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    // split keeping empty cells: a blank last column ("...,0.47,") is a cell too
    std::vector<std::string> cells(1);
    for (const char ch : line) {
      if (ch == ',') {
        cells.emplace_back();
      } else {
        cells.back() += ch;
      }
    }
    if (cells.size() < columns.size()) {
      throw Error(fmt::format("{}: row {} has {} columns, the header {}", (dir / "metrics.csv").string(), row,
                              cells.size(), columns.size()));
    }
    for (size_t k = 0; k < columns.size(); ++k) {
      const std::string& cell = cells[k];
      try {
        data[columns[k]].push_back(std::stod(cell));
      } catch (const std::exception&) {
        data[columns[k]].push_back(NAN);
      }
    }
  }
  if (!data.count("samples")) throw Error((dir / "metrics.csv").string() + ": no 'samples' column");
  const auto& x = data["samples"];
  // a trailing mean over about 1 % of the run, for the per-step rates that are noisy
  auto smoothed = [&](const std::vector<double>& v) {
    const size_t w = std::max<size_t>(1, v.size() / 100);
    std::vector<double> out(v.size());
    double sum = 0;
    for (size_t i = 0; i < v.size(); ++i) {
      sum += v[i];
      if (i >= w) sum -= v[i - w];
      out[i] = sum / static_cast<double>(std::min(i + 1, w));
    }
    return out;
  };
  struct Candidate {
    std::string title, unit;
    std::vector<std::string> columns;  // a column ending in '*' takes every column with that prefix
    bool log_y{false}, smooth{false};
  };
  // every panel whose columns the run has: ppo's, dagger's, and the locomotion task's extras
  const std::vector<Candidate> candidates = {
      {"mean episode return", "return", {"mean_return"}},
      {"mean episode length", "steps", {"mean_episode_length"}},
      {"value loss", "loss", {"value_loss"}, true},
      {"surrogate loss", "loss", {"surrogate_loss"}},
      {"policy entropy", "nats", {"entropy"}},
      {"kl(old || new)", "nats", {"kl"}, true},
      {"learning rate", "lr", {"learning_rate"}, true},
      {"action std", "action units", {"action_std"}},
      {"training success", "share of ended episodes", {"success_rate", "nav/success_rate", "nav/success_rate_physics"}},
      {"held-out worlds (scripts/heldout-curve)", "%", {"heldout/*"}},
      {"reward terms (per step, smoothed)", "reward", {"reward/*"}, false, true},
      {"distillation loss (per term)", "loss", {"loss_action", "loss_command", "loss_latent", "loss_motion"}, true},
      {"motion estimate rmse", "m/s, m, rad", {"motion_rmse/*"}, true},
      {"dagger mixing", "probability", {"beta", "teacher_share"}},
      {"falls per robot-step (smoothed)", "share", {"fall_rate"}, false, true},
      {"terrain level (mean)", "level", {"terrain_level"}},
      {"curriculum (command share; PGCL mean level)", "share, level", {"curriculum", "posture_mastery"}},
      {"reached command ranges", "m/s, rad/s, m, rad", {"range/*"}},
      {"throughput", "samples / s", {"samples_per_s"}},
      {"where an iteration's time goes", "s", {"collect_s", "fit_s", "time/*"}},
  };
  std::vector<Panel> panels;
  for (const Candidate& c : candidates) {
    Panel p;
    p.title = c.title;
    p.x_label = "environment steps";
    p.y_label = c.unit;
    p.log_y = c.log_y;
    for (const std::string& col : c.columns) {
      const bool prefix = col.ends_with('*');
      const std::string stem = prefix ? col.substr(0, col.size() - 1) : col;
      for (const std::string& name : columns) {
        if (prefix ? name.starts_with(stem) : name == stem) {
          p.series.push_back({prefix ? name.substr(stem.size()) : name, x, c.smooth ? smoothed(data[name]) : data[name]});
        }
      }
    }
    // a panel whose every line stays at one value says nothing (a curriculum that is off); a run
    // of one row keeps them all
    bool varies = x.size() < 2 && !p.series.empty();
    for (const Series& s : p.series) {
      double lo = INFINITY, hi = -INFINITY;
      for (double v : s.y) {
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
      }
      varies = varies || hi > lo;
    }
    if (varies) panels.push_back(std::move(p));
  }
  if (panels.empty()) throw Error((dir / "metrics.csv").string() + ": no column that a learning curve draws, or none that changes");
  write_panels_png(panels, 3, "learning curves: " + dir.string(), out);
}

}  // namespace hipan
