#include "hipan/plan/traversability.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hipan/core/parallel.h"
#include "hipan/plan/gvd.h"

namespace hipan {

namespace {

// one cell of the footprint of a heading class
struct Sample {
  int dx{0}, dy{0};
  double v_lo{0}, v_hi{0};  // lateral offsets (body frame) its contents may have
};

}  // namespace

int Traversability::heading_class(double direction) const {
  double a = std::fmod(direction, kPi);
  if (a < 0) a += kPi;
  const int k = static_cast<int>(std::lround(a / (kPi / headings)));
  return k % headings;
}

bool Traversability::passable_any(int ix, int iy) const {
  if (!in_grid(ix, iy)) return false;
  for (int k = 0; k < headings; ++k) {
    if (passage[index(k, ix, iy)] != Passage::kBlocked) return true;
  }
  return false;
}

Traversability Traversability::build(const WorldMaps& maps, const RobotShape& shape,
                                     const TraversabilityConfig& config) {
  Traversability t;
  t.nx = maps.nx;
  t.ny = maps.ny;
  t.headings = config.headings;
  t.resolution = maps.resolution;
  const RobotShapeConfig& sc = shape.config();
  const double res = maps.resolution;
  const int K = config.headings;
  const size_t ncell = static_cast<size_t>(t.nx) * t.ny;
  t.passage.assign(ncell * K, Passage::kBlocked);
  t.height.assign(ncell * K, 0.0f);
  t.roll.assign(ncell * K, 0.0f);
  t.standing.assign(ncell, 0);

  // the footprint of a class covers headings within ±half_step of its centre;
  // a cell is included when any point of it can lie under a body whose centre
  // is anywhere in the robot's cell: hence two cell half-diagonals of slack
  const double half_step = 0.5 * kPi / K;
  const double slack = 2.0 * res * std::sqrt(0.5);
  const double a = sc.half_length * std::cos(half_step) + sc.half_width * std::sin(half_step);
  const double b = sc.half_length * std::sin(half_step) + sc.half_width * std::cos(half_step);
  const double reach_u = a + sc.margin + slack, reach_v = b + sc.margin + slack;
  const int span = static_cast<int>(std::ceil(std::hypot(reach_u, reach_v) / res)) + 1;
  std::vector<std::vector<Sample>> samples(K);
  for (int k = 0; k < K; ++k) {
    const double phi = k * kPi / K;
    const double c = std::cos(phi), s = std::sin(phi);
    for (int dy = -span; dy <= span; ++dy) {
      for (int dx = -span; dx <= span; ++dx) {
        const double x = dx * res, y = dy * res;
        const double u = c * x + s * y, v = -s * x + c * y;
        if (std::abs(u) > reach_u || std::abs(v) > reach_v) continue;
        const double e = std::abs(u) * std::sin(half_step) + slack;
        samples[k].push_back({dx, dy, v - e, v + e});
      }
    }
  }
  // the top of the body over each sample, per roll (independent of the cell)
  const int R = static_cast<int>(config.rolls.size());
  std::vector<std::vector<std::vector<double>>> top(K, std::vector<std::vector<double>>(R));
  for (int k = 0; k < K; ++k) {
    for (int r = 0; r < R; ++r) {
      for (const Sample& smp : samples[k]) {
        top[k][r].push_back(shape.max_top_offset(smp.v_lo, smp.v_hi, config.rolls[r]));
      }
    }
  }
  const Posture nominal = shape.nominal();
  const double nominal_top = shape.top_height(nominal) + sc.margin;
  const double ground_span = *std::max_element(maps.ground.begin(), maps.ground.end()) -
                             *std::min_element(maps.ground.begin(), maps.ground.end());
  const bool check_steps = ground_span > sc.max_step;

  // cells far from anything lower than the nominal top are free at every heading
  std::vector<uint8_t> low(ncell);
  for (size_t i = 0; i < ncell; ++i) low[i] = maps.clearance[i] < nominal_top;
  const std::vector<float> dist_low = euclidean_distance(low, t.nx, t.ny, res);
  const double circumscribed = std::hypot(reach_u, reach_v) + res;

  parallel_for(t.ny, [&](int64_t iy64) {
    const int iy = static_cast<int>(iy64);
    std::vector<double> clear;
    for (int ix = 0; ix < t.nx; ++ix) {
      const size_t cell = maps.index(ix, iy);
      const double border = std::min({maps.center_x(ix), maps.center_y(iy),
                                      t.nx * res - maps.center_x(ix), t.ny * res - maps.center_y(iy)});
      if (!check_steps && dist_low[cell] > circumscribed && border > circumscribed) {
        for (int k = 0; k < K; ++k) {
          t.passage[t.index(k, ix, iy)] = Passage::kFree;
          t.height[t.index(k, ix, iy)] = static_cast<float>(nominal.height);
        }
        t.standing[cell] = 1;
        continue;
      }
      const double g0 = maps.ground[cell];
      bool standing = true;
      for (int k = 0; k < K; ++k) {
        const auto& ss = samples[k];
        clear.resize(ss.size());
        double min_clear = std::numeric_limits<double>::infinity();
        bool blocked = false;
        for (size_t i = 0; i < ss.size(); ++i) {
          const int x = ix + ss[i].dx, y = iy + ss[i].dy;
          if (!maps.in_grid(x, y)) {
            blocked = true;
            break;
          }
          const size_t c = maps.index(x, y);
          if (check_steps && std::abs(maps.ground[c] - g0) > sc.max_step) {
            blocked = true;
            break;
          }
          // the free gap above the ground under the robot's centre
          clear[i] = static_cast<double>(maps.ceiling[c]) - g0;
          min_clear = std::min(min_clear, clear[i]);
        }
        const size_t out = t.index(k, ix, iy);
        if (blocked) continue;
        if (min_clear >= nominal_top) {
          t.passage[out] = Passage::kFree;
          t.height[out] = static_cast<float>(nominal.height);
          continue;
        }
        // the first roll (smallest first) under which some reachable height fits
        for (int r = 0; r < R; ++r) {
          double h_max = std::numeric_limits<double>::infinity();
          for (size_t i = 0; i < ss.size() && h_max > 0; ++i) {
            if (std::isinf(top[k][r][i]) || std::isinf(clear[i])) continue;
            h_max = std::min(h_max, clear[i] - sc.margin - top[k][r][i]);
          }
          const auto range = shape.height_range(config.rolls[r]);
          const double h = std::min({h_max, range[1], nominal.height});
          if (h >= range[0]) {
            const bool nominal_fits = config.rolls[r] == 0.0 && h >= nominal.height - 1e-9;
            t.passage[out] = nominal_fits ? Passage::kFree : Passage::kNeedsPosture;
            t.height[out] = static_cast<float>(h);
            t.roll[out] = static_cast<float>(config.rolls[r]);
            break;
          }
        }
      }
      for (int k = 0; k < K; ++k) standing = standing && t.passage[t.index(k, ix, iy)] == Passage::kFree;
      t.standing[cell] = standing;
    }
  });
  return t;
}

}  // namespace hipan
