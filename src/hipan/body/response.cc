#include "hipan/body/response.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "hipan/core/config.h"
#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/world/family.h"

namespace hipan {

namespace fs = std::filesystem;

namespace {
const std::array<const char*, kNumCommands> kNames{"vx", "vy", "wz", "h", "roll"};
}

ResponsePoint ChannelResponse::at(double command) const {
  const double c = std::abs(command);
  if (points.empty()) return {};
  if (c <= points.front().command) return points.front();
  if (c >= points.back().command) return points.back();
  for (size_t i = 1; i < points.size(); ++i) {
    if (c > points[i].command) continue;
    const ResponsePoint& a = points[i - 1];
    const ResponsePoint& b = points[i];
    const double t = (c - a.command) / std::max(1e-12, b.command - a.command);
    auto mix = [t](double x, double y) { return x + t * (y - x); };
    return {c, mix(a.delay, b.delay), mix(a.tau, b.tau), mix(a.gain, b.gain), mix(a.noise, b.noise)};
  }
  return points.back();
}

namespace {

// the cell of v on an increasing axis and the fraction along it, clamped at the edges
void locate(const std::vector<double>& axis, double v, size_t* i, double* t) {
  *i = 0, *t = 0.0;
  if (axis.size() == 1 || v <= axis.front()) return;
  if (v >= axis.back()) {
    *i = axis.size() - 2, *t = 1.0;
    return;
  }
  size_t k = 1;
  while (axis[k] < v) ++k;
  *i = k - 1, *t = (v - axis[k - 1]) / (axis[k] - axis[k - 1]);
}

}  // namespace

double PostureTable::lookup(const std::vector<double>& table, double height, double roll) const {
  if (empty() || table.size() != heights.size() * rolls.size()) return 0.0;
  size_t ih = 0, ir = 0;
  double th = 0, tr = 0;
  locate(heights, height, &ih, &th);
  locate(rolls, roll, &ir, &tr);
  const size_t nr = rolls.size();
  auto at = [&](size_t h, size_t r) { return table[std::min(h, heights.size() - 1) * nr + std::min(r, nr - 1)]; };
  const double lo = at(ih, ir) + tr * (at(ih, ir + 1) - at(ih, ir));
  const double hi = at(ih + 1, ir) + tr * (at(ih + 1, ir + 1) - at(ih + 1, ir));
  return lo + th * (hi - lo);
}

double RollRateHazard::excess_falls_per_s(double rate) const {
  if (empty() || fall_rate.size() != rates.size()) return 0.0;
  size_t i = 0;
  double t = 0;
  locate(rates, std::abs(rate), &i, &t);
  const double f = fall_rate[i] + t * (fall_rate[std::min(i + 1, rates.size() - 1)] - fall_rate[i]);
  return std::max(0.0, f - fall_rate.front());
}

namespace {
// the cell of x among increasing lower edges (the first cell also holds what lies below it)
size_t cell_of(const std::vector<double>& edges, double x) {
  size_t i = 0;
  while (i + 1 < edges.size() && x >= edges[i + 1]) ++i;
  return i;
}
}  // namespace

size_t KnockHazard::cell(double speed, double height) const {
  return cell_of(speeds, speed) * heights.size() + cell_of(heights, height);
}

double KnockHazard::probability(double speed, double height) const {
  if (empty() || fall_probability.size() != speeds.size() * heights.size()) return 0.0;
  return fall_probability[cell(speed, height)];
}

double PostureTable::deviation(double height, double roll) const { return lookup(joint_deviation, height, roll); }
double PostureTable::falls_per_s(double height, double roll) const { return lookup(fall_rate, height, roll); }

ResponseModel ResponseModel::provisional() {
  // provisional: typical of legged_gym-style policies at 50 hz (one or two policy steps of delay,
  // 0.1-0.3 s lags), until `hipan eval locomotion --calibrate` measures ours (docs/body.md)
  ResponseModel m;
  m.source = "provisional";
  const std::array<std::array<double, 2>, kNumCommands> ranges{
      {{-1.5, 1.5}, {-1.0, 1.0}, {-1.5, 1.5}, {0.1, 0.4}, {-1.0, 1.0}}};
  const std::array<double, kNumCommands> accel{3.0, 3.0, 6.0, 1.0, 4.0};
  const std::array<ResponsePoint, kNumCommands> small{{{0.0, 0.04, 0.20, 0.95, 0.03},
                                                        {0.0, 0.04, 0.20, 0.90, 0.03},
                                                        {0.0, 0.04, 0.15, 0.95, 0.05},
                                                        {0.0, 0.04, 0.25, 1.00, 0.005},
                                                        {0.0, 0.04, 0.20, 0.95, 0.02}}};
  for (int k = 0; k < kNumCommands; ++k) {
    ChannelResponse& ch = m.channels[k];
    ch.name = kNames[k];
    ch.range = ranges[k];
    ch.accel = accel[k];
    ResponsePoint big = small[k];
    big.command = std::max(std::abs(ranges[k][0]), std::abs(ranges[k][1]));
    big.gain = small[k].gain - 0.05;
    big.noise = small[k].noise * 2;
    ch.points = {small[k], big};
  }
  return m;
}

ResponseModel ResponseModel::load(const fs::path& file) { return from_config(ConfigReader::load(file)); }

ResponseModel ResponseModel::from_config(const ConfigReader& root) {
  if (root.get_string("format", "") != kResponseFormat) {
    root.fail("format", fmt::format("\"{}\"", kResponseFormat));
  }
  ResponseModel m;
  m.source = root.get_string("source", root.file());
  const ConfigReader chs = root.child("channels");
  for (int k = 0; k < kNumCommands; ++k) {
    if (!chs.has(kNames[k])) chs.fail(kNames[k], "a channel entry (range, accel, points)");
    const ConfigReader c = chs.child(kNames[k]);
    ChannelResponse& ch = m.channels[k];
    ch.name = kNames[k];
    ch.range = c.get_range("range", ch.range);
    ch.accel = c.get_positive("accel", ch.accel);
    for (const ConfigReader& p : c.list("points")) {
      ResponsePoint r;
      r.command = p.get_nonnegative("command", 0);
      r.delay = p.get_nonnegative("delay", 0);
      r.tau = p.get_positive("tau", 0.1);
      r.gain = p.get_double("gain", 1.0);
      r.noise = p.get_nonnegative("noise", 0);
      if (!ch.points.empty() && r.command < ch.points.back().command) {
        c.fail("points", "points by increasing command size");
      }
      ch.points.push_back(r);
    }
    if (ch.points.empty()) c.fail("points", "at least one response point");
  }
  if (root.has("posture")) {
    const ConfigReader p = root.child("posture");
    PostureTable& t = m.posture;
    t.heights = p.get_increasing("heights", {});
    t.rolls = p.get_increasing("rolls", {});
    t.joint_deviation = p.get_doubles("joint_deviation", {});
    t.fall_rate = p.get_doubles("fall_rate", {});
    t.height_reach = p.get_range("height_reach", t.height_reach);
    t.roll_reach = p.get_range("roll_reach", t.roll_reach);
    const size_t cells = t.heights.size() * t.rolls.size();
    if (t.joint_deviation.size() != cells) {
      p.fail("joint_deviation", fmt::format("{} values (heights x rolls, by height)", cells));
    }
    if (t.fall_rate.size() != cells) p.fail("fall_rate", fmt::format("{} values (heights x rolls, by height)", cells));
  }
  if (root.has("roll_rate")) {
    const ConfigReader p = root.child("roll_rate");
    RollRateHazard& h = m.roll_rate;
    h.rates = p.get_increasing("rates", {}, 0.0);
    h.fall_rate = p.get_doubles("fall_rate", {});
    h.amplitude = p.get_positive("amplitude", h.amplitude);
    if (h.fall_rate.size() != h.rates.size()) p.fail("fall_rate", fmt::format("{} values, one per rate", h.rates.size()));
    for (double f : h.fall_rate) {
      if (!(f >= 0) || !std::isfinite(f)) p.fail("fall_rate", "non-negative falls per second");
    }
  }
  if (root.has("knock")) {
    const ConfigReader p = root.child("knock");
    KnockHazard& k = m.knock;
    k.speeds = p.get_increasing("speeds", {}, 0.0);
    k.heights = p.get_increasing("heights", {}, 0.0);
    k.fall_probability = p.get_doubles("fall_probability", {});
    for (double n : p.get_doubles("collisions", {})) {
      if (!(n >= 0 && n < 1e9) || n != std::floor(n)) p.fail("collisions", "whole counts >= 0, one per cell");
      k.collisions.push_back(static_cast<int>(n));
    }
    k.window = p.get_positive("window", k.window);
    k.source = p.get_string("source", "");
    const size_t cells = k.speeds.size() * k.heights.size();
    if (k.fall_probability.size() != cells) {
      p.fail("fall_probability", fmt::format("{} values (speeds x heights, by speed)", cells));
    }
    for (double f : k.fall_probability) {
      if (!(f >= 0 && f <= 1)) p.fail("fall_probability", "probabilities in [0, 1]");
    }
    if (!k.collisions.empty() && k.collisions.size() != cells) p.fail("collisions", fmt::format("{} counts", cells));
  }
  if (root.has("motion_estimate")) {
    const ConfigReader p = root.child("motion_estimate");
    const std::vector<double> e = p.get_doubles("error", {});
    if (e.size() != 5 || *std::min_element(e.begin(), e.end()) < 0) {
      p.fail("error", "five non-negative rmse values: vx, vy, vz (m/s), h (m), roll (rad)");
    }
    std::copy(e.begin(), e.end(), m.motion_estimate_error.begin());
    m.motion_estimate_source = p.get_string("source", "");
  }
  root.check_unknown();
  return m;
}

void ResponseModel::save(const fs::path& file) const {
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "format" << YAML::Value << kResponseFormat;
  e << YAML::Key << "source" << YAML::Value << source;
  e << YAML::Key << "channels" << YAML::Value << YAML::BeginMap;
  for (const ChannelResponse& ch : channels) {
    e << YAML::Key << ch.name << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "range" << YAML::Value << YAML::Flow << std::vector<double>{ch.range[0], ch.range[1]};
    e << YAML::Key << "accel" << YAML::Value << ch.accel;
    e << YAML::Key << "points" << YAML::Value << YAML::BeginSeq;
    for (const ResponsePoint& p : ch.points) {
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "command" << YAML::Value << p.command << YAML::Key << "delay"
        << YAML::Value << p.delay << YAML::Key << "tau" << YAML::Value << p.tau << YAML::Key << "gain" << YAML::Value
        << p.gain << YAML::Key << "noise" << YAML::Value << p.noise << YAML::EndMap;
    }
    e << YAML::EndSeq << YAML::EndMap;
  }
  e << YAML::EndMap;
  if (!posture.empty()) {
    const PostureTable& t = posture;
    e << YAML::Key << "posture" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "heights" << YAML::Value << YAML::Flow << t.heights;
    e << YAML::Key << "rolls" << YAML::Value << YAML::Flow << t.rolls;
    e << YAML::Key << "joint_deviation" << YAML::Value
      << YAML::Flow << t.joint_deviation;
    e << YAML::Key << "fall_rate" << YAML::Value << YAML::Flow
      << t.fall_rate;
    e << YAML::Key << "height_reach" << YAML::Value << YAML::Flow << std::vector<double>{t.height_reach[0], t.height_reach[1]};
    e << YAML::Key << "roll_reach" << YAML::Value << YAML::Flow << std::vector<double>{t.roll_reach[0], t.roll_reach[1]};
    e << YAML::EndMap;
  }
  if (!roll_rate.empty()) {
    e << YAML::Key << "roll_rate" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "rates" << YAML::Value << YAML::Flow << roll_rate.rates;
    e << YAML::Key << "fall_rate" << YAML::Value << YAML::Flow << roll_rate.fall_rate;
    e << YAML::Key << "amplitude" << YAML::Value << roll_rate.amplitude;
    e << YAML::EndMap;
  }
  if (!knock.empty()) {
    e << YAML::Key << "knock" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "speeds" << YAML::Value << YAML::Flow << knock.speeds;
    e << YAML::Key << "heights" << YAML::Value << YAML::Flow << knock.heights;
    e << YAML::Key << "fall_probability" << YAML::Value << YAML::Flow << knock.fall_probability;
    e << YAML::Key << "collisions" << YAML::Value << YAML::Flow << knock.collisions;
    e << YAML::Key << "window" << YAML::Value << knock.window;
    e << YAML::Key << "source" << YAML::Value << knock.source;
    e << YAML::EndMap;
  }
  if (std::any_of(motion_estimate_error.begin(), motion_estimate_error.end(), [](double x) { return x > 0; })) {
    e << YAML::Key << "motion_estimate" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "error" << YAML::Value << YAML::Flow
      << std::vector<double>(motion_estimate_error.begin(), motion_estimate_error.end());
    e << YAML::Key << "source" << YAML::Value << motion_estimate_source;
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
  write_file_atomic(file, std::string(e.c_str()) + "\n");
}

double ResponseModel::max_delay() const {
  double d = 0;
  for (const auto& ch : channels) {
    for (const auto& p : ch.points) d = std::max(d, p.delay);
  }
  return d;
}

ResponseModel default_response() {
  const fs::path calibrated = config_dir().parent_path() / "models" / "lowlevel" / "response.yaml";
  if (ConfigReader::exists(calibrated)) return ResponseModel::load(calibrated);
  // a config copy (HIPAN_CONFIG_DIR) without models/ beside it lands here: say so once, since every
  // body-tier number and the planner's reach then come from the provisional model
  static const bool warned = [&] {
    spdlog::warn("no calibrated response at {}: the body tier and the robot's reach use the provisional model",
                 calibrated.string());
    return true;
  }();
  (void)warned;
  return ResponseModel::provisional();
}

RobotShapeConfig reach_shape(const PostureTable& posture, RobotShapeConfig base) {
  if (posture.empty()) return base;
  const auto& h = posture.height_reach;
  const auto& r = posture.roll_reach;
  const double lo = std::max(base.height_limits[0], h[0]), hi = std::min(base.height_limits[1], h[1]);
  if (!(lo < base.nominal_height && base.nominal_height < hi)) {
    throw Error(fmt::format("the measured posture reach [{:.3f}, {:.3f}] m excludes the nominal height {:.2f} m",
                            h[0], h[1], base.nominal_height));
  }
  base.height_limits = {lo, hi};
  base.max_roll = std::min(base.max_roll, std::max(0.0, std::min(-r[0], r[1])));
  return base;
}

PlannerConfig reach_planner_config(const PostureTable& posture) {
  // the file's planner, its body's height and roll then narrowed to the reach (cached: read once)
  static const PlannerConfig file = PlannerConfig::load_default();
  PlannerConfig c = file;
  c.shape = reach_shape(posture, file.shape);
  return c;
}

PlannerConfig robot_planner_config() { return reach_planner_config(default_response().posture); }

}  // namespace hipan
