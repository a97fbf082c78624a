#include "hipan/body/response.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fmt/format.h>

#include "hipan/core/config.h"
#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/world/family.h"

namespace hipan {

namespace fs = std::filesystem;

namespace {
const std::array<const char*, kNumChannels> kNames{"vx", "vy", "wz", "h", "roll"};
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

ResponseModel ResponseModel::provisional() {
  // provisional: typical of legged_gym-style policies at 50 hz (one or two policy steps of delay,
  // 0.1-0.3 s lags), until `hipan eval locomotion --calibrate` measures ours (docs/body.md)
  ResponseModel m;
  m.source = "provisional";
  const std::array<std::array<double, 2>, kNumChannels> ranges{
      {{-1.5, 1.5}, {-1.0, 1.0}, {-1.5, 1.5}, {0.1, 0.4}, {-1.0, 1.0}}};
  const std::array<double, kNumChannels> accel{3.0, 3.0, 6.0, 1.0, 4.0};
  const std::array<ResponsePoint, kNumChannels> small{{{0.0, 0.04, 0.20, 0.95, 0.03},
                                                        {0.0, 0.04, 0.20, 0.90, 0.03},
                                                        {0.0, 0.04, 0.15, 0.95, 0.05},
                                                        {0.0, 0.04, 0.25, 1.00, 0.005},
                                                        {0.0, 0.04, 0.20, 0.95, 0.02}}};
  for (int k = 0; k < kNumChannels; ++k) {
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

ResponseModel ResponseModel::load(const fs::path& file) {
  const ConfigReader root = ConfigReader::load(file);
  if (root.get_string("format", "") != kResponseFormat) {
    root.fail("format", fmt::format("\"{}\"", kResponseFormat));
  }
  ResponseModel m;
  m.source = root.get_string("source", file.string());
  const ConfigReader chs = root.child("channels");
  for (int k = 0; k < kNumChannels; ++k) {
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
  e << YAML::EndMap << YAML::EndMap;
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
  if (fs::exists(calibrated)) return ResponseModel::load(calibrated);
  return ResponseModel::provisional();
}

}  // namespace hipan
