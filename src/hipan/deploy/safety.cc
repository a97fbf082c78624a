#include "hipan/deploy/safety.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace hipan {

SafetyConfig SafetyConfig::from_config(const ConfigReader& c) {
  SafetyConfig s;
  s.soft_start_s = c.get_nonnegative("soft_start_s", s.soft_start_s);
  s.tilt_limit = c.get_positive("tilt_limit", s.tilt_limit);
  if (s.tilt_limit > M_PI / 2) c.fail("tilt_limit", "an angle in (0, pi/2] rad");
  s.joints_stale_s = c.get_positive("joints_stale_s", s.joints_stale_s);
  s.imu_stale_s = c.get_positive("imu_stale_s", s.imu_stale_s);
  s.depth_stale_s = c.get_positive("depth_stale_s", s.depth_stale_s);
  s.command_stale_s = c.get_positive("command_stale_s", s.command_stale_s);
  s.hold_s = c.get_nonnegative("hold_s", s.hold_s);
  s.target_margin = c.get_nonnegative("target_margin", s.target_margin);
  s.max_target_rate = c.get_positive("max_target_rate", s.max_target_rate);
  s.torque_fraction = c.get_positive("torque_fraction", s.torque_fraction);
  if (s.torque_fraction > 1) c.fail("torque_fraction", "a fraction in (0, 1] of the motors' limits");
  s.damp_kd = c.get_positive("damp_kd", s.damp_kd);
  s.dry_run = c.get_bool("dry_run", s.dry_run);
  c.check_unknown();
  return s;
}

SafetyConfig SafetyConfig::load_default() {
  return from_config(ConfigReader::load(config_dir() / "deploy" / "safety.yaml"));
}

const char* safety_mode_name(SafetyMode m) {
  switch (m) {
    case SafetyMode::kSoftStart: return "soft-start";
    case SafetyMode::kRun: return "run";
    case SafetyMode::kHold: return "hold";
    case SafetyMode::kDamp: return "damp";
  }
  return "?";
}

SafetyLayer::SafetyLayer(const SafetyConfig& config, const RobotSpec& robot) : config_(config), robot_(robot) {}

void SafetyLayer::reset() {
  started_ = false;
  out_ = SafetyOutput{};
}

std::string SafetyLayer::stale(const SafetyInput& in) const {
  const auto old = [&](double at, double limit) { return at < 0 || in.now - at > limit; };
  if (old(in.joints_at, config_.joints_stale_s)) return "joint state stale";
  if (old(in.imu_at, config_.imu_stale_s)) return "imu stale";
  if (old(in.depth_at, config_.depth_stale_s)) return "depth stale";
  if (old(in.command_at, config_.command_stale_s)) return "command stale";
  if (!in.has_target) return "no low-level target";
  return "";
}

const SafetyOutput& SafetyLayer::step(const SafetyInput& in) {
  if (!started_) {
    started_ = true;
    start_time_ = last_time_ = in.now;
    start_q_ = last_target_ = in.q;
    out_.mode = SafetyMode::kSoftStart;
  }
  out_.clamped = out_.rate_limited = out_.torque_limited = 0;
  out_.send = !config_.dry_run;
  const bool tilted = std::abs(in.roll) > config_.tilt_limit || std::abs(in.pitch) > config_.tilt_limit;
  if (out_.mode != SafetyMode::kDamp && tilted) {
    out_.mode = SafetyMode::kDamp;
    out_.reason = fmt::format("tilt: roll {:.2f}, pitch {:.2f} rad beyond {:.2f}", in.roll, in.pitch, config_.tilt_limit);
  }
  if (out_.mode == SafetyMode::kDamp) {
    // no stiffness: the trunk settles onto the ground, its joints damped
    out_.target = in.q, out_.kp = 0, out_.kd = config_.damp_kd;
    last_target_ = in.q, last_time_ = in.now;
    return out_;
  }
  if (out_.mode == SafetyMode::kSoftStart) {
    const double s = config_.soft_start_s > 0 ? std::clamp((in.now - start_time_) / config_.soft_start_s, 0.0, 1.0) : 1.0;
    const double w = s * s * (3 - 2 * s);  // smoothstep: no jump in the targets' rate at either end
    std::array<double, kNumJoints> want{};
    for (int j = 0; j < kNumJoints; ++j) want[j] = start_q_[j] + w * (robot_.q0[j] - start_q_[j]);
    out_.reason = "soft start";
    bound_targets(in, want);
    if (s >= 1) out_.mode = SafetyMode::kRun, out_.reason.clear();
    return out_;
  }
  const std::string why = stale(in);
  if (why.empty()) {
    out_.mode = SafetyMode::kRun, out_.reason.clear();
    bound_targets(in, in.target);
    return out_;
  }
  if (out_.mode != SafetyMode::kHold) out_.mode = SafetyMode::kHold, hold_since_ = in.now;
  out_.reason = why;
  if (in.now - hold_since_ >= config_.hold_s) {
    out_.mode = SafetyMode::kDamp;
    out_.reason = fmt::format("{} for {:.2f} s: damped", why, in.now - hold_since_);
    out_.target = in.q, out_.kp = 0, out_.kd = config_.damp_kd;
    last_target_ = in.q, last_time_ = in.now;
    return out_;
  }
  bound_targets(in, robot_.q0);  // the stance
  return out_;
}

void SafetyLayer::bound_targets(const SafetyInput& in, std::array<double, kNumJoints> want) {
  const double dt = std::max(0.0, in.now - last_time_);
  const double step = config_.max_target_rate * dt;
  const double kp = robot_.kp, kd = robot_.kd;
  for (int j = 0; j < kNumJoints; ++j) {
    const double lo = robot_.q_min[j] + config_.target_margin, hi = robot_.q_max[j] - config_.target_margin;
    double t = std::isfinite(want[j]) ? want[j] : last_target_[j];  // a non-finite target keeps the last one
    if (t < lo || t > hi) t = std::clamp(t, lo, hi), ++out_.clamped;
    if (std::abs(t - last_target_[j]) > step) t = last_target_[j] + std::copysign(step, t - last_target_[j]), ++out_.rate_limited;
    // the pd torque the motor would apply, kept within its limit: the target pulled towards q
    const double limit = config_.torque_fraction * robot_.torque_limit[j];
    const double torque = kp * (t - in.q[j]) - kd * in.qd[j];
    if (std::abs(torque) > limit) {
      t = in.q[j] + (std::copysign(limit, torque) + kd * in.qd[j]) / kp;
      t = std::clamp(t, lo, hi);
      ++out_.torque_limited;
    }
    out_.target[j] = t;
  }
  out_.kp = kp, out_.kd = kd;
  last_target_ = out_.target, last_time_ = in.now;
}

}  // namespace hipan
