#include "hipan/plan/search.h"

#include <cmath>
#include <limits>
#include <queue>

namespace hipan {

namespace {

constexpr int kMoves[8][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};

double octile(int x0, int y0, int x1, int y1) {
  const int dx = std::abs(x1 - x0), dy = std::abs(y1 - y0);
  return std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy);
}

// the heading class of each of the 8 moves
std::array<int, 8> move_classes(const Traversability& t) {
  std::array<int, 8> k{};
  for (int m = 0; m < 8; ++m) k[m] = t.heading_class(std::atan2(kMoves[m][1], kMoves[m][0]));
  return k;
}

double path_length(const Traversability& t, const std::vector<int>& cells) {
  double len = 0;
  for (size_t i = 1; i < cells.size(); ++i) {
    len += std::hypot(cells[i] % t.nx - cells[i - 1] % t.nx, cells[i] / t.nx - cells[i - 1] / t.nx);
  }
  return len * t.resolution;
}

GridPath trace(const Traversability& t, const std::vector<int>& parent, int start, int goal,
               double cost) {
  GridPath p;
  p.found = true;
  p.cost = cost * t.resolution;
  for (int c = goal; c != start; c = parent[c]) p.cells.push_back(c);
  p.cells.push_back(start);
  std::reverse(p.cells.begin(), p.cells.end());
  p.length = path_length(t, p.cells);
  return p;
}

// shared best-first search from `start`; heuristic_scale 0 gives dijkstra, goal -1 expands every
// reachable cell. g: the costs in cells, parent: the tree; returns whether the goal was closed
bool best_first(const Traversability& t, int start, int goal, const std::vector<float>* w, double heuristic_scale,
                std::vector<double>& g, std::vector<int>& parent) {
  const size_t n = static_cast<size_t>(t.nx) * t.ny;
  g.assign(n, std::numeric_limits<double>::infinity());
  parent.assign(n, -1);
  std::vector<uint8_t> closed(n, 0);
  const auto classes = move_classes(t);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const int gx = goal >= 0 ? goal % t.nx : 0, gy = goal >= 0 ? goal / t.nx : 0;
  const auto h = [&](int x, int y) { return goal >= 0 ? heuristic_scale * octile(x, y, gx, gy) : 0.0; };
  g[start] = 0;
  open.push({h(start % t.nx, start / t.nx), start});
  while (!open.empty()) {
    const int c = open.top().second;
    open.pop();
    if (closed[c]) continue;
    closed[c] = 1;
    if (c == goal) return true;
    const int cx = c % t.nx, cy = c / t.nx;
    for (int m = 0; m < 8; ++m) {
      const int x = cx + kMoves[m][0], y = cy + kMoves[m][1];
      if (!t.passable(classes[m], cx, cy) || !t.passable(classes[m], x, y)) continue;
      const int nb = y * t.nx + x;
      if (closed[nb]) continue;
      const double step = (m % 2 ? std::sqrt(2.0) : 1.0) * (w ? (*w)[nb] : 1.0);
      if (g[c] + step < g[nb]) {
        g[nb] = g[c] + step;
        parent[nb] = c;
        open.push({g[nb] + h(x, y), nb});
      }
    }
  }
  return false;
}

GridPath best_first_path(const Traversability& t, int start, int goal, const std::vector<float>* w,
                         double heuristic_scale) {
  std::vector<double> g;
  std::vector<int> parent;
  if (!best_first(t, start, goal, w, heuristic_scale, g, parent)) return {};
  return trace(t, parent, start, goal, g[goal]);
}

}  // namespace

bool move_allowed(const Traversability& t, int ix, int iy, int dx, int dy) {
  const int k = t.heading_class(std::atan2(dy, dx));
  return t.passable(k, ix, iy) && t.passable(k, ix + dx, iy + dy);
}

bool line_of_sight(const Traversability& t, int from, int to) {
  const int x0 = from % t.nx, y0 = from / t.nx, x1 = to % t.nx, y1 = to / t.nx;
  if (from == to) return t.passable_any(x0, y0);
  const int k = t.heading_class(std::atan2(y1 - y0, x1 - x0));
  bool ok = true;
  for_each_cell_on_segment(x0, y0, x1, y1, [&](int x, int y) { ok = ok && t.passable(k, x, y); });
  return ok;
}

bool line_of_sight(const Traversability& t, double x0, double y0, double x1, double y1) {
  // amanatides-woo walk over the cells the segment crosses, in cell units
  const double r = t.resolution;
  const double ax = x0 / r, ay = y0 / r, bx = x1 / r, by = y1 / r;
  int x = static_cast<int>(std::floor(ax)), y = static_cast<int>(std::floor(ay));
  const int xe = static_cast<int>(std::floor(bx)), ye = static_cast<int>(std::floor(by));
  const double dx = bx - ax, dy = by - ay;
  if (std::abs(dx) < 1e-12 && std::abs(dy) < 1e-12) return t.passable_any(x, y);
  const int k = t.heading_class(std::atan2(dy, dx));
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double step_x = std::abs(dx) < 1e-12 ? kInf : std::abs(1.0 / dx);
  const double step_y = std::abs(dy) < 1e-12 ? kInf : std::abs(1.0 / dy);
  double next_x = std::abs(dx) < 1e-12 ? kInf : ((dx > 0 ? x + 1 - ax : ax - x) * step_x);
  double next_y = std::abs(dy) < 1e-12 ? kInf : ((dy > 0 ? y + 1 - ay : ay - y) * step_y);
  if (!t.passable(k, x, y)) return false;
  while (x != xe || y != ye) {
    if (std::min(next_x, next_y) > 1.0) break;
    if (std::abs(next_x - next_y) < 1e-12) {
      // exactly through a corner: the diagonal cells share the point
      x += sx, y += sy, next_x += step_x, next_y += step_y;
    } else if (next_x < next_y) {
      x += sx, next_x += step_x;
    } else {
      y += sy, next_y += step_y;
    }
    if (!t.passable(k, x, y)) return false;
  }
  return true;
}

GridPath astar(const Traversability& t, int start, int goal, const std::vector<float>* w) {
  return best_first_path(t, start, goal, w, 1.0);
}

GridPath dijkstra(const Traversability& t, int start, int goal, const std::vector<float>* w) {
  return best_first_path(t, start, goal, w, 0.0);
}

std::vector<float> cost_to_go(const Traversability& t, int goal) {
  std::vector<float> out(static_cast<size_t>(t.nx) * t.ny, std::numeric_limits<float>::infinity());
  if (goal < 0 || goal >= static_cast<int>(out.size())) return out;
  std::vector<double> g;
  std::vector<int> parent;
  best_first(t, goal, -1, nullptr, 0.0, g, parent);  // the moves are symmetric: from the goal is to it
  for (size_t c = 0; c < out.size(); ++c) {
    if (std::isfinite(g[c])) out[c] = static_cast<float>(g[c] * t.resolution);
  }
  return out;
}

GridPath any_angle(const Traversability& t, int start, int goal) {
  const size_t n = static_cast<size_t>(t.nx) * t.ny;
  std::vector<double> g(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  std::vector<uint8_t> closed(n, 0);
  const auto classes = move_classes(t);
  auto dist = [&](int a, int b) { return std::hypot(a % t.nx - b % t.nx, a / t.nx - b / t.nx); };
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  g[start] = 0;
  parent[start] = start;
  open.push({dist(start, goal), start});
  while (!open.empty()) {
    const auto [f, c] = open.top();
    open.pop();
    if (closed[c]) continue;
    const int cx = c % t.nx, cy = c / t.nx;
    // lazy check: the assumed straight line from the parent must be clear;
    // if not, fall back to the best closed grid neighbour
    if (parent[c] != c && !line_of_sight(t, parent[c], c)) {
      g[c] = std::numeric_limits<double>::infinity();
      for (int m = 0; m < 8; ++m) {
        const int x = cx - kMoves[m][0], y = cy - kMoves[m][1];
        if (!t.in_grid(x, y)) continue;
        const int nb = y * t.nx + x;
        if (!closed[nb] || !t.passable(classes[m], x, y) || !t.passable(classes[m], cx, cy)) continue;
        const double cand = g[nb] + (m % 2 ? std::sqrt(2.0) : 1.0);
        if (cand < g[c]) {
          g[c] = cand;
          parent[c] = nb;
        }
      }
      if (std::isinf(g[c])) continue;  // cannot happen: c was reached from a closed neighbour
      if (f < g[c] + dist(c, goal) - 1e-9) {
        // the fixed cost is higher than its queue key: requeue instead of expanding
        open.push({g[c] + dist(c, goal), c});
        continue;
      }
    }
    closed[c] = 1;
    if (c == goal) {
      GridPath p;
      p.found = true;
      for (int v = goal; v != start; v = parent[v]) p.cells.push_back(v);
      p.cells.push_back(start);
      std::reverse(p.cells.begin(), p.cells.end());
      p.cost = g[goal] * t.resolution;
      p.length = path_length(t, p.cells);
      return p;
    }
    for (int m = 0; m < 8; ++m) {
      const int x = cx + kMoves[m][0], y = cy + kMoves[m][1];
      if (!t.passable(classes[m], cx, cy) || !t.passable(classes[m], x, y)) continue;
      const int nb = y * t.nx + x;
      if (closed[nb]) continue;
      const int p = parent[c];
      const double cand = g[p] + dist(p, nb);
      if (cand < g[nb]) {
        g[nb] = cand;
        parent[nb] = p;
        open.push({cand + dist(nb, goal), nb});
      }
    }
  }
  return {};
}

std::vector<int> connected_components(const Traversability& t) {
  const size_t n = static_cast<size_t>(t.nx) * t.ny;
  std::vector<int> comp(n, -1);
  const auto classes = move_classes(t);
  std::vector<int> stack;
  int next = 0;
  for (size_t s = 0; s < n; ++s) {
    if (comp[s] >= 0 || !t.passable_any(static_cast<int>(s % t.nx), static_cast<int>(s / t.nx))) continue;
    comp[s] = next;
    stack.push_back(static_cast<int>(s));
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      const int cx = c % t.nx, cy = c / t.nx;
      for (int m = 0; m < 8; ++m) {
        const int x = cx + kMoves[m][0], y = cy + kMoves[m][1];
        if (!t.passable(classes[m], cx, cy) || !t.passable(classes[m], x, y)) continue;
        const int nb = y * t.nx + x;
        if (comp[nb] < 0) {
          comp[nb] = next;
          stack.push_back(nb);
        }
      }
    }
    ++next;
  }
  return comp;
}

}  // namespace hipan
