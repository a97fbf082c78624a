#include "hipan/body/body_model.h"

#include <algorithm>
#include <cmath>

#include "hipan/core/error.h"
#include "hipan/plan/gvd.h"

namespace hipan {

BodyConfig BodyConfig::from_config(const ConfigReader& c) {
  BodyConfig b;
  b.dt = c.get_positive("dt", b.dt);
  b.substeps = static_cast<int>(c.get_int("substeps", b.substeps));
  if (b.substeps < 1) c.fail("substeps", "a positive integer");
  b.noise = c.get_bool("noise", b.noise);
  b.margin = c.get_nonnegative("margin", b.margin);
  b.falls = c.get_bool("falls", b.falls);
  b.pitch_base = c.get_positive("pitch_base", b.pitch_base);
  return b;
}

BodyWorld::BodyWorld(const WorldMaps& m, const RobotShape& s) : maps(m), shape(s) {
  const RobotShapeConfig& sc = s.config();
  // the tallest body any posture makes, and steep ground: a body farther than its circumradius
  // from every such cell cannot meet anything (ground within max_step / 8 of each neighbour
  // cannot rise by max_step across the footprint's radius)
  double tallest = 0;
  for (double roll : {0.0, 0.5 * sc.max_roll, sc.max_roll}) {
    tallest = std::max(tallest, s.top_height({sc.height_limits[1], roll}));
  }
  std::vector<uint8_t> hazard(static_cast<size_t>(m.nx) * m.ny, 0);
  for (int iy = 0; iy < m.ny; ++iy) {
    for (int ix = 0; ix < m.nx; ++ix) {
      const size_t c = m.index(ix, iy);
      bool h = static_cast<double>(m.ceiling[c]) - m.ground[c] < tallest + 0.05;
      for (int dy = -1; dy <= 1 && !h; ++dy) {
        for (int dx = -1; dx <= 1 && !h; ++dx) {
          if (!m.in_grid(ix + dx, iy + dy)) continue;
          h = std::abs(m.ground[m.index(ix + dx, iy + dy)] - m.ground[c]) > sc.max_step / 8;
        }
      }
      hazard[c] = h;
    }
  }
  hazard_distance = euclidean_distance(hazard, m.nx, m.ny, m.resolution);
  circumradius = std::hypot(sc.half_length, std::max(sc.half_width, sc.half_thickness + sc.half_width));
}

BodyModel::BodyModel(const BodyWorld& world, const ResponseModel& response, const BodyConfig& config)
    : world_(world), maps_(world.maps), shape_(world.shape), response_(response), config_(config) {
  const double sub_dt = config_.dt / config_.substeps;
  max_delay_steps_ = static_cast<int>(std::ceil(response_.max_delay() / sub_dt)) + 1;
}

double BodyModel::ground_at(double x, double y) const {
  const int ix = maps_.cell_x(x), iy = maps_.cell_y(y);
  if (!maps_.in_grid(ix, iy)) return 0.0;
  return maps_.ground[maps_.index(ix, iy)];
}

void BodyModel::reset(double x, double y, double yaw, const Posture& posture) {
  state_ = BodyState{};
  state_.x = x, state_.y = y, state_.yaw = yaw;
  state_.height = posture.height, state_.roll = posture.roll;
  state_.z = ground_at(x, y) + posture.height;
  state_.pitch = pitch_at(x, y, yaw);
  fell_ = knocked_ = last_hit_ = false;
  last_roll_command_ = posture.roll;
  mean_ = {0, 0, 0, posture.height, posture.roll};
  noise_.fill(0);
  // before the episode the body was at rest in this posture: that is what the delays replay first
  history_.assign(max_delay_steps_, Command{0, 0, 0, posture.height, posture.roll});
}

bool BodyModel::collides(double x, double y, double yaw, double height, double roll) const {
  const RobotShapeConfig& sc = shape_.config();
  const double res = maps_.resolution;
  {
    // open space: nothing that could touch the body within its reach (plus a cell's diagonal)
    const int cx = maps_.cell_x(x), cy = maps_.cell_y(y);
    const double border = std::min({x, y, maps_.nx * res - x, maps_.ny * res - y});
    if (maps_.in_grid(cx, cy) && border > world_.circumradius + res &&
        world_.hazard_distance[maps_.index(cx, cy)] > world_.circumradius + config_.margin + 1.5 * res) {
      return false;
    }
  }
  // the section's upper envelope: from its leftmost corner up to its highest and down to its
  // rightmost (a rolled rectangle), interpolated per column
  const RobotShape::Section sec = shape_.section(roll);
  std::array<double, 2> left = sec[0], right = sec[0], peak = sec[0];
  for (const auto& p : sec) {
    if (p[0] < left[0] || (p[0] == left[0] && p[1] > left[1])) left = p;
    if (p[0] > right[0] || (p[0] == right[0] && p[1] > right[1])) right = p;
    if (p[1] > peak[1]) peak = p;
  }
  auto top_at = [&](double v) {
    if (v <= peak[0]) return peak[0] - left[0] < 1e-12 ? peak[1] : left[1] + (peak[1] - left[1]) * (v - left[0]) / (peak[0] - left[0]);
    return right[0] - peak[0] < 1e-12 ? peak[1] : peak[1] + (right[1] - peak[1]) * (v - peak[0]) / (right[0] - peak[0]);
  };
  const double L = sc.half_length + config_.margin;
  const auto lat = shape_.lateral_extent(roll);
  const double v0 = lat[0] - config_.margin, v1 = lat[1] + config_.margin;
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double W = std::max(std::abs(v0), std::abs(v1));
  const double ex = L * std::abs(c) + W * std::abs(s), ey = L * std::abs(s) + W * std::abs(c);
  const int ix0 = maps_.cell_x(x - ex), ix1 = maps_.cell_x(x + ex);
  const int iy0 = maps_.cell_y(y - ey), iy1 = maps_.cell_y(y + ey);
  if (!maps_.in_grid(ix0, iy0) || !maps_.in_grid(ix1, iy1)) return true;  // leaves the map
  const int centre_x = maps_.cell_x(x), centre_y = maps_.cell_y(y);
  const double g0 = maps_.ground[maps_.index(centre_x, centre_y)];
  for (int iy = iy0; iy <= iy1; ++iy) {
    const double dy = (iy + 0.5) * res - y;
    for (int ix = ix0; ix <= ix1; ++ix) {
      const double dx = (ix + 0.5) * res - x;
      const double u = c * dx + s * dy, v = -s * dx + c * dy;
      if (std::abs(u) > L || v < v0 || v > v1) continue;
      const size_t cell = maps_.index(ix, iy);
      if (std::abs(maps_.ground[cell] - g0) > sc.max_step) return true;  // a step too high, or a drop
      // the body's top above the ground at this lateral offset, against the free gap there
      const double top = height + top_at(std::clamp(v, lat[0], lat[1])) + config_.margin;
      if (static_cast<double>(maps_.ceiling[cell]) - g0 < top) return true;
    }
  }
  return false;
}

bool BodyModel::step(const Command& raw, Rng& rng) {
  const double sub_dt = config_.dt / config_.substeps;
  // the low level only knows its trained ranges
  Command cmd = raw;
  for (int k = 0; k < kNumCommands; ++k) {
    const auto& r = response_.channels[k].range;
    cmd[k] = std::clamp(std::isfinite(cmd[k]) ? cmd[k] : 0.0, r[0], r[1]);
  }
  // the response to this command, constant over the step's sub-steps
  std::array<ResponsePoint, kNumCommands> p;
  std::array<double, kNumCommands> lag{}, rho{};
  for (int k = 0; k < kNumCommands; ++k) {
    p[k] = response_.channels[k].at(cmd[k]);
    lag[k] = 1.0 - std::exp(-sub_dt / p[k].tau);
    rho[k] = std::exp(-sub_dt / std::max(p[k].tau, sub_dt));
  }
  bool hit = false;
  // the approach, for a knock: the speed and height the body had before this step
  const double approach_speed = std::hypot(state_.vx, state_.vy), approach_height = state_.height;
  for (int sub = 0; sub < config_.substeps; ++sub) {
    history_.push_back(cmd);
    while (static_cast<int>(history_.size()) > max_delay_steps_) history_.pop_front();
    std::array<double, kNumCommands> achieved{};
    for (int k = 0; k < kNumCommands; ++k) {
      const ChannelResponse& ch = response_.channels[k];
      const int d = std::min(static_cast<int>(history_.size()) - 1, static_cast<int>(std::lround(p[k].delay / sub_dt)));
      const double target = p[k].gain * history_[history_.size() - 1 - d][k];
      double next = mean_[k] + (target - mean_[k]) * lag[k];
      const double dmax = ch.accel * sub_dt;
      next = std::clamp(next, mean_[k] - dmax, mean_[k] + dmax);
      mean_[k] = next;
      if (config_.noise && p[k].noise > 0) {
        noise_[k] = rho[k] * noise_[k] + std::sqrt(1 - rho[k] * rho[k]) * p[k].noise * rng.normal();
      }
      achieved[k] = mean_[k] + (config_.noise ? noise_[k] : 0.0);
    }
    double h = achieved[3], roll = achieved[4];
    const auto hr = shape_.height_range(roll);
    if (hr[0] <= hr[1]) h = std::clamp(h, hr[0], hr[1]);
    BodyState& s = state_;
    const double yaw1 = s.yaw + achieved[2] * sub_dt;
    const double ym = s.yaw + 0.5 * achieved[2] * sub_dt;
    const double dx = (achieved[0] * std::cos(ym) - achieved[1] * std::sin(ym)) * sub_dt;
    const double dy = (achieved[0] * std::sin(ym) + achieved[1] * std::cos(ym)) * sub_dt;
    double nx = s.x + dx, ny = s.y + dy, nyaw = yaw1;
    if (collides(nx, ny, nyaw, h, roll)) {
      hit = true;
      // the posture first: a body standing up under a table stays down
      if (collides(s.x, s.y, s.yaw, h, roll)) {
        h = s.height, roll = s.roll;
        mean_[3] = h, mean_[4] = roll;
      }
      // then the planar motion, blocked or slid along the obstacle: the larger of the two
      // axis-aligned parts that fits, turning if the turn fits
      const double yaws[2] = {yaw1, s.yaw};
      bool moved = !collides(nx, ny, nyaw, h, roll);
      for (int k = 0; k < 2 && !moved; ++k) {
        const double yw = yaws[k];
        const bool x_ok = !collides(s.x + dx, s.y, yw, h, roll);
        const bool y_ok = !collides(s.x, s.y + dy, yw, h, roll);
        if (x_ok && (!y_ok || std::abs(dx) >= std::abs(dy))) {
          nx = s.x + dx, ny = s.y, nyaw = yw, moved = true;
        } else if (y_ok) {
          nx = s.x, ny = s.y + dy, nyaw = yw, moved = true;
        } else if (!collides(s.x, s.y, yw, h, roll)) {
          nx = s.x, ny = s.y, nyaw = yw, moved = true;
        }
      }
      if (!moved) nx = s.x, ny = s.y, nyaw = s.yaw;
    }
    // what moved the body, in its frame
    const double mx = nx - s.x, my = ny - s.y;
    const double c = std::cos(ym), sn = std::sin(ym);
    s.vx = (c * mx + sn * my) / sub_dt;
    s.vy = (-sn * mx + c * my) / sub_dt;
    s.wz = (nyaw - s.yaw) / sub_dt;
    s.x = nx, s.y = ny;
    s.yaw = std::remainder(nyaw, 2 * kPi);
    s.height = h, s.roll = roll;
    s.z = ground_at(s.x, s.y) + h;
  }
  state_.pitch = pitch_at(state_.x, state_.y, state_.yaw);
  // the fall hazard of the commanded posture (drawn only where it is on: other streams unchanged)
  const double roll_rate = (cmd[4] - last_roll_command_) / config_.dt;
  last_roll_command_ = cmd[4];
  if (config_.falls && !response_.posture.empty() && !fell_) {
    const double rate = response_.posture.falls_per_s(cmd[3], cmd[4]) + response_.roll_rate.excess_falls_per_s(roll_rate);
    if (rate > 0 && rng.uniform() < 1.0 - std::exp(-rate * config_.dt)) fell_ = true;
  }
  // a collision's onset fells the robot with the physics tier's measured chance (issue #45; drawn
  // only where the response has the table: other streams unchanged)
  if (config_.falls && !response_.knock.empty() && !fell_ && hit && !last_hit_) {
    if (rng.uniform() < response_.knock.probability(approach_speed, approach_height)) fell_ = knocked_ = true;
  }
  last_hit_ = hit;
  return hit;
}

double BodyModel::pitch_at(double x, double y, double yaw) const {
  // the ground bilinear between cell centres (a cell lookup over a 0.376 m base is off by up to 27 %)
  auto smooth = [&](double px, double py) {
    const double r = maps_.resolution;
    const double fx = px / r - 0.5, fy = py / r - 0.5;
    const int ix = static_cast<int>(std::floor(fx)), iy = static_cast<int>(std::floor(fy));
    const double tx = fx - ix, ty = fy - iy;
    auto g = [&](int cx, int cy) {
      cx = std::clamp(cx, 0, maps_.nx - 1), cy = std::clamp(cy, 0, maps_.ny - 1);
      return static_cast<double>(maps_.ground[maps_.index(cx, cy)]);
    };
    const double lo = g(ix, iy) + tx * (g(ix + 1, iy) - g(ix, iy));
    const double hi = g(ix, iy + 1) + tx * (g(ix + 1, iy + 1) - g(ix, iy + 1));
    return lo + ty * (hi - lo);
  };
  const double half = 0.5 * config_.pitch_base, c = std::cos(yaw), s = std::sin(yaw);
  const double front = smooth(x + half * c, y + half * s), back = smooth(x - half * c, y - half * s);
  return -std::atan2(front - back, config_.pitch_base);
}

}  // namespace hipan
