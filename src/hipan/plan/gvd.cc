#include "hipan/plan/gvd.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace hipan {

namespace {

// 1d squared distance transform of f (Felzenszwalb & Huttenlocher 2012)
void edt_1d(const double* f, int n, double* d, int* v, double* z) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  int k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = kInf;
  for (int q = 1; q < n; ++q) {
    if (std::isinf(f[q])) continue;
    if (std::isinf(f[v[k]])) {
      v[k] = q;
      continue;
    }
    double s = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2.0 * q - 2.0 * v[k]);
    while (k > 0 && s <= z[k]) {
      --k;
      s = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2.0 * q - 2.0 * v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = std::isinf(f[v[k]]) ? kInf : dq * dq + f[v[k]];
  }
}

}  // namespace

std::vector<float> euclidean_distance(const std::vector<uint8_t>& mask, int nx, int ny,
                                      double resolution) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int n = std::max(nx, ny);
  std::vector<double> grid(static_cast<size_t>(nx) * ny), f(n), d(n), z(n + 1);
  std::vector<int> v(n);
  for (size_t i = 0; i < grid.size(); ++i) grid[i] = mask[i] ? 0.0 : kInf;
  for (int x = 0; x < nx; ++x) {
    for (int y = 0; y < ny; ++y) f[y] = grid[static_cast<size_t>(y) * nx + x];
    edt_1d(f.data(), ny, d.data(), v.data(), z.data());
    for (int y = 0; y < ny; ++y) grid[static_cast<size_t>(y) * nx + x] = d[y];
  }
  std::vector<float> out(grid.size());
  for (int y = 0; y < ny; ++y) {
    edt_1d(&grid[static_cast<size_t>(y) * nx], nx, d.data(), v.data(), z.data());
    for (int x = 0; x < nx; ++x) {
      out[static_cast<size_t>(y) * nx + x] = static_cast<float>(std::sqrt(d[x]) * resolution);
    }
  }
  return out;
}

Gvd Gvd::build(const Traversability& trav, const GvdConfig& config) {
  Gvd g;
  g.nx = trav.nx;
  g.ny = trav.ny;
  g.resolution = trav.resolution;
  const size_t n = static_cast<size_t>(g.nx) * g.ny;
  g.obstacle.assign(n, 0);
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) g.obstacle[g.index(ix, iy)] = !trav.passable_any(ix, iy);
  }
  // label obstacle components (8-connected); the map border is one more obstacle
  g.label.assign(n, -1);
  int components = 0;
  std::vector<int> stack;
  for (size_t s = 0; s < n; ++s) {
    if (!g.obstacle[s] || g.label[s] >= 0) continue;
    g.label[s] = components;
    stack.push_back(static_cast<int>(s));
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      const int cx = c % g.nx, cy = c / g.nx;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = cx + dx, y = cy + dy;
          if (x < 0 || y < 0 || x >= g.nx || y >= g.ny) continue;
          const size_t m = g.index(x, y);
          if (g.obstacle[m] && g.label[m] < 0) {
            g.label[m] = components;
            stack.push_back(static_cast<int>(m));
          }
        }
      }
    }
    ++components;
  }
  const int border = components;

  // brushfire: a dijkstra wave with chamfer steps (1, sqrt 2) from every obstacle
  g.distance.assign(n, std::numeric_limits<float>::infinity());
  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  for (size_t s = 0; s < n; ++s) {
    const int x = static_cast<int>(s % g.nx), y = static_cast<int>(s / g.nx);
    if (g.obstacle[s]) {
      g.distance[s] = 0;
      open.push({0.0f, static_cast<int>(s)});
    } else if (x == 0 || y == 0 || x == g.nx - 1 || y == g.ny - 1) {
      g.distance[s] = static_cast<float>(0.5 * g.resolution);
      g.label[s] = border;
      open.push({g.distance[s], static_cast<int>(s)});
    }
  }
  const float step[2] = {static_cast<float>(g.resolution),
                         static_cast<float>(g.resolution * std::sqrt(2.0))};
  while (!open.empty()) {
    const auto [dist, c] = open.top();
    open.pop();
    if (dist > g.distance[c]) continue;
    const int cx = c % g.nx, cy = c / g.nx;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int x = cx + dx, y = cy + dy;
        if (x < 0 || y < 0 || x >= g.nx || y >= g.ny) continue;
        const size_t m = g.index(x, y);
        const float nd = dist + step[dx != 0 && dy != 0];
        if (nd < g.distance[m]) {
          g.distance[m] = nd;
          g.label[m] = g.label[c];
          open.push({nd, static_cast<int>(m)});
        }
      }
    }
  }
  // voronoi cells: free cells where fronts from two different components meet
  g.voronoi.assign(n, 0);
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      const size_t c = g.index(ix, iy);
      if (g.obstacle[c] || g.distance[c] < config.min_clearance) continue;
      for (int d = 0; d < 4; ++d) {
        const int x = ix + (d == 0) - (d == 1), y = iy + (d == 2) - (d == 3);
        if (x < 0 || y < 0 || x >= g.nx || y >= g.ny) continue;
        const size_t m = g.index(x, y);
        if (!g.obstacle[m] && g.label[m] != g.label[c] && g.label[m] >= 0 && g.label[c] >= 0) {
          g.voronoi[c] = 1;
          break;
        }
      }
    }
  }
  return g;
}

}  // namespace hipan
