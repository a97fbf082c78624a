// graph search on the traversability grid. the robot moves between the 8
// neighbours of a cell; a move is allowed when both cells are passable at
// the move's heading class. a straight segment (any angle) is allowed when
// every cell it crosses is passable at the segment's heading class.
#pragma once

#include <cstdlib>
#include <vector>

#include "hipan/plan/traversability.h"

namespace hipan {

struct GridPath {
  bool found{false};
  std::vector<int> cells;  // cell indices iy * nx + ix, start first
  double cost{0};          // the search's cost (length times any cell weights)
  double length{0};        // euclidean length through the cell centres, m
};

/// True if the 8-neighbour move from (ix, iy) by (dx, dy) is allowed.
bool move_allowed(const Traversability& t, int ix, int iy, int dx, int dy);

/// True if the straight segment between two cell centres is allowed.
bool line_of_sight(const Traversability& t, int from, int to);

/// True if the straight segment between two points (metres) is allowed.
bool line_of_sight(const Traversability& t, double x0, double y0, double x1, double y1);

/// Calls fn(ix, iy) for every cell whose closure holds a stretch of the
/// segment between two cell centres, in order (at an exact corner crossing
/// only the two diagonal cells, which share the corner point).
template <class Fn>
void for_each_cell_on_segment(int x0, int y0, int x1, int y1, Fn&& fn);

/// A* on the 8-connected grid; `weights` (ny x nx), if given, multiplies
/// the cost of entering each cell (>= 1).
GridPath astar(const Traversability& t, int start, int goal,
               const std::vector<float>* weights = nullptr);

/// Dijkstra's algorithm on the same graph (a reference for tests).
GridPath dijkstra(const Traversability& t, int start, int goal,
                  const std::vector<float>* weights = nullptr);

/// The geodesic cost-to-go to `goal` from every cell over the same graph, in metres (the
/// 8-neighbour moves' lengths); +inf where the goal cannot be reached, and everywhere when the
/// goal is off the grid. The moves are symmetric, so one dijkstra from the goal gives it.
std::vector<float> cost_to_go(const Traversability& t, int goal);

/// Lazy Theta* (Nash, Koenig & Tovey 2010): any-angle shortest paths.
GridPath any_angle(const Traversability& t, int start, int goal);

/// Connected components of the move graph: (ny x nx) ids, -1 where blocked.
std::vector<int> connected_components(const Traversability& t);

// --- implementation of the template ---

template <class Fn>
void for_each_cell_on_segment(int x0, int y0, int x1, int y1, Fn&& fn) {
  // a supercover walk: compare when the segment crosses the next x and y cell boundaries
  const int dx = std::abs(x1 - x0), dy = std::abs(y1 - y0);
  const int sx = x1 > x0 ? 1 : -1, sy = y1 > y0 ? 1 : -1;
  int x = x0, y = y0;
  fn(x, y);
  // which cell boundary comes next: x after nx steps, y after ny steps
  int nx = 0, ny = 0;
  while (nx < dx || ny < dy) {
    const long long decision = (1LL + 2 * nx) * dy - (1LL + 2 * ny) * dx;
    if (decision == 0) {
      // exactly through a corner: the point lies on the closure of both diagonal
      // cells, which is what the (closed-cell) traversability guarantees
      x += sx, y += sy, ++nx, ++ny;
    } else if (decision < 0) {
      x += sx, ++nx;
    } else {
      y += sy, ++ny;
    }
    fn(x, y);
  }
}

}  // namespace hipan
