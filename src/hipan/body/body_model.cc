#include "hipan/body/body_model.h"

#include <algorithm>
#include <cmath>

#include "hipan/core/error.h"

namespace hipan {

BodyConfig BodyConfig::from_config(const ConfigReader& c) {
  BodyConfig b;
  b.dt = c.get_positive("dt", b.dt);
  b.substeps = static_cast<int>(c.get_int("substeps", b.substeps));
  if (b.substeps < 1) c.fail("substeps", "a positive integer");
  b.noise = c.get_bool("noise", b.noise);
  b.margin = c.get_nonnegative("margin", b.margin);
  return b;
}

BodyModel::BodyModel(const WorldMaps& maps, const RobotShape& shape, const ResponseModel& response,
                     const BodyConfig& config)
    : maps_(maps), shape_(shape), response_(response), config_(config) {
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
  mean_ = {0, 0, 0, posture.height, posture.roll};
  noise_.fill(0);
  // before the episode the body was at rest in this posture: that is what the delays replay first
  history_.assign(max_delay_steps_, Command{0, 0, 0, posture.height, posture.roll});
}

bool BodyModel::collides(double x, double y, double yaw, double height, double roll) const {
  const RobotShapeConfig& sc = shape_.config();
  const double res = maps_.resolution;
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
      const double top = height + shape_.top_offset(std::clamp(v, lat[0], lat[1]), roll) + config_.margin;
      if (static_cast<double>(maps_.ceiling[cell]) - g0 < top) return true;
    }
  }
  return false;
}

bool BodyModel::step(const Command& raw, Rng& rng) {
  const double sub_dt = config_.dt / config_.substeps;
  // the low level only knows its trained ranges
  Command cmd = raw;
  for (int k = 0; k < kNumChannels; ++k) {
    const auto& r = response_.channels[k].range;
    cmd[k] = std::clamp(std::isfinite(cmd[k]) ? cmd[k] : 0.0, r[0], r[1]);
  }
  bool hit = false;
  for (int sub = 0; sub < config_.substeps; ++sub) {
    history_.push_back(cmd);
    while (static_cast<int>(history_.size()) > max_delay_steps_) history_.pop_front();
    std::array<double, kNumChannels> achieved{};
    for (int k = 0; k < kNumChannels; ++k) {
      const ChannelResponse& ch = response_.channels[k];
      const ResponsePoint p = ch.at(cmd[k]);
      const int d = std::min(static_cast<int>(history_.size()) - 1, static_cast<int>(std::lround(p.delay / sub_dt)));
      const double target = p.gain * history_[history_.size() - 1 - d][k];
      double next = mean_[k] + (target - mean_[k]) * (1.0 - std::exp(-sub_dt / p.tau));
      const double dmax = ch.accel * sub_dt;
      next = std::clamp(next, mean_[k] - dmax, mean_[k] + dmax);
      mean_[k] = next;
      if (config_.noise && p.noise > 0) {
        const double rho = std::exp(-sub_dt / std::max(p.tau, sub_dt));
        noise_[k] = rho * noise_[k] + std::sqrt(1 - rho * rho) * p.noise * rng.normal();
      }
      achieved[k] = mean_[k] + (config_.noise ? noise_[k] : 0.0);
    }
    // the posture first: a body standing up under a table stays down
    double h = achieved[3], roll = achieved[4];
    const auto hr = shape_.height_range(roll);
    if (hr[0] <= hr[1]) h = std::clamp(h, hr[0], hr[1]);
    BodyState& s = state_;
    if (collides(s.x, s.y, s.yaw, h, roll)) {
      hit = true;
      h = s.height, roll = s.roll;
      mean_[3] = h, mean_[4] = roll;
    }
    // then the planar motion, blocked or slid along the obstacle
    const double yaw1 = s.yaw + achieved[2] * sub_dt;
    const double ym = s.yaw + 0.5 * achieved[2] * sub_dt;
    const double dx = (achieved[0] * std::cos(ym) - achieved[1] * std::sin(ym)) * sub_dt;
    const double dy = (achieved[0] * std::sin(ym) + achieved[1] * std::cos(ym)) * sub_dt;
    double nx = s.x + dx, ny = s.y + dy, nyaw = yaw1;
    if (collides(nx, ny, nyaw, h, roll)) {
      hit = true;
      // slide: the larger of the two axis-aligned parts that fits, turning if the turn fits
      const double yaws[2] = {yaw1, s.yaw};
      bool moved = false;
      for (double yw : yaws) {
        const bool x_ok = !collides(s.x + dx, s.y, yw, h, roll);
        const bool y_ok = !collides(s.x, s.y + dy, yw, h, roll);
        if (x_ok && (!y_ok || std::abs(dx) >= std::abs(dy))) {
          nx = s.x + dx, ny = s.y, nyaw = yw, moved = true;
        } else if (y_ok) {
          nx = s.x, ny = s.y + dy, nyaw = yw, moved = true;
        } else if (!collides(s.x, s.y, yw, h, roll)) {
          nx = s.x, ny = s.y, nyaw = yw, moved = true;
        }
        if (moved) break;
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
  return hit;
}

}  // namespace hipan
