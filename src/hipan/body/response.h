// the low level's closed-loop response to the high level's commands, per
// channel (vx, vy, wz, h, roll): a pure delay, a first-order lag, a
// steady-state gain, an acceleration limit and tracking noise, each a
// piecewise-linear function of the command's size. measured from the
// low-level student (`hipan eval locomotion --calibrate`, file
// "hipan-response/1"), it is the fast body model's dynamics (SPEC
// Departures 2).
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace hipan {

inline constexpr const char* kResponseFormat = "hipan-response/1";
inline constexpr int kNumChannels = 5;  // vx, vy, wz, h, roll (SPEC §3)

/// The response at one command size |c|.
struct ResponsePoint {
  double command{0};  // |c| where these values were measured
  double delay{0};    // s, pure delay before the response starts
  double tau{0.1};    // s, first-order time constant after the delay
  double gain{1.0};   // steady state / command
  double noise{0.0};  // std of the tracked quantity around its mean, in its unit
};

struct ChannelResponse {
  std::string name;
  std::array<double, 2> range{-1, 1};  // the commands the low level was trained on
  double accel{1e9};                   // |d(response)/dt| bound, unit / s
  std::vector<ResponsePoint> points;   // by increasing |c|
  /// Linear interpolation of the points in |c|, clamped at the ends.
  ResponsePoint at(double command) const;
};

struct ResponseModel {
  std::string source;  // "provisional", or the policy file it was measured from
  std::array<ChannelResponse, kNumChannels> channels;

  /// The documented provisional defaults (used until the low level is calibrated).
  static ResponseModel provisional();
  static ResponseModel load(const std::filesystem::path& file);
  void save(const std::filesystem::path& file) const;
  /// The largest delay over channels and points, s.
  double max_delay() const;
};

/// models/lowlevel/response.yaml when it exists, else the provisional model.
ResponseModel default_response();

}  // namespace hipan
