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

#include "hipan/core/config.h"
#include "hipan/plan/planner.h"
#include "hipan/robot/obs_layout.h"

namespace hipan {

inline constexpr const char* kResponseFormat = "hipan-response/1";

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

/// The low level holding a posture (`hipan eval locomotion --calibrate`, its posture sweep): per
/// commanded (h, roll) on a grid, while it walks and turns at random moderate speeds, the steady
/// joint deviation ||q - q0||^2 (the high level's r8 on the body tier), the falls per second (the
/// body tier's fall hazard), and the posture it reached. Empty until measured.
struct PostureTable {
  std::vector<double> heights, rolls;   // the commanded grid, increasing (m, rad)
  std::vector<double> joint_deviation;  // (heights x rolls) rad^2, row-major by height
  std::vector<double> fall_rate;        // (heights x rolls) falls per second
  std::array<double, 2> height_reach{0.10, 0.40};  // the achieved range over the grid, m
  std::array<double, 2> roll_reach{-1.0, 1.0};     // rad
  bool empty() const { return heights.empty(); }
  /// Bilinear in (h, roll), clamped to the grid.
  double deviation(double height, double roll) const;
  double falls_per_s(double height, double roll) const;
  /// The interpolation of one (heights x rolls) table.
  double lookup(const std::vector<double>& table, double height, double roll) const;
};

/// The low level changing its roll while it walks (`hipan eval locomotion --calibrate-roll-rate`):
/// per commanded roll rate, the roll command sweeping between -amplitude and +amplitude at that rate
/// while the robot walks and turns at random moderate speeds, the falls per second. The posture table
/// holds each posture; this is what changing it costs. Empty until measured.
struct RollRateHazard {
  std::vector<double> rates;      // rad/s, increasing; the first is the baseline (0: roll held at +-amplitude)
  std::vector<double> fall_rate;  // falls per second, one per rate
  double amplitude{0.67};         // rad
  bool empty() const { return rates.empty(); }
  /// The falls per second that a roll command changing at |rate| rad/s adds to the posture hazard:
  /// linear in the table, clamped at its ends, less the baseline's, and at least 0.
  double excess_falls_per_s(double rate) const;
};

/// A collision's chance of ending in a fall on the physics tier (issue #45; `hipan eval
/// knock-hazard`, from physics-tier evaluations): per (approach speed, height) cell, the share of
/// collisions after which the robot fell within `window` s. The body tier draws it at each
/// collision's onset, so that a body-tier navigator learns what a knock costs. Empty until measured.
struct KnockHazard {
  std::vector<double> speeds;            // the cells' lower edges, m/s, increasing from 0
  std::vector<double> heights;           // the cells' lower edges, m, increasing from 0
  std::vector<double> fall_probability;  // (speeds x heights), row-major by speed
  std::vector<int> collisions;           // (speeds x heights): what each cell's share was measured on
  double window{1.0};                    // s from a collision's onset to a fall it caused
  std::string source;                    // what it was measured on
  bool empty() const { return speeds.empty(); }
  /// The index (row-major by speed) of the cell holding (speed, height): below the first edge is the
  /// first cell, above the last the last.
  size_t cell(double speed, double height) const;
  /// The share of the cell holding (speed, height); 0 when empty.
  double probability(double speed, double height) const;
};

struct ResponseModel {
  std::string source;  // "provisional", or the policy file it was measured from
  std::array<ChannelResponse, kNumCommands> channels;
  PostureTable posture;  // empty: not measured (r8 falls back to its config estimate, no falls)
  RollRateHazard roll_rate;  // empty: not measured (no hazard from roll changes)
  KnockHazard knock;         // empty: not measured (a body-tier collision never fells the robot)
  /// The low-level student's motion estimator's error, rmse of x_m_hat (vx, vy, vz m/s, h m, roll
  /// rad), measured with the student (its last dagger iteration's motion_rmse/*): the body tier,
  /// which has no estimator to run, adds noise of this size to x_m, in training and in evaluation
  /// alike (SPEC Departures 7). All zero: not measured (x_m_hat = x_m).
  std::array<double, 5> motion_estimate_error{};
  std::string motion_estimate_source;  // where motion_estimate_error was measured

  /// The documented provisional defaults (used until the low level is calibrated).
  static ResponseModel provisional();
  static ResponseModel load(const std::filesystem::path& file);
  /// The same from a parsed file (`source` defaults to the file's name); checks unknown fields.
  static ResponseModel from_config(const ConfigReader& root);
  void save(const std::filesystem::path& file) const;
  /// The largest delay over channels and points, s.
  double max_delay() const;
};

/// models/lowlevel/response.yaml when it exists, else the provisional model.
ResponseModel default_response();

/// The robot shape whose posture limits are what this low level reaches (issue #17: one source for
/// the reach): the height limits are the command range of `base` narrowed to the measured
/// height_reach, and max_roll the smaller of |roll_reach| on either side (the shape is symmetric),
/// within base's. An unmeasured table leaves base as it is. The planner, the task sampler and the
/// body tier all take their shape from here, so that l is a path this robot can follow.
RobotShapeConfig reach_shape(const PostureTable& posture, RobotShapeConfig base = {});
/// The planner's configuration (configs/nav/planner.yaml) with reach_shape(posture) of its body
/// as the robot.
PlannerConfig reach_planner_config(const PostureTable& posture);
/// reach_planner_config for the shipped low level (default_response()).
PlannerConfig robot_planner_config();

}  // namespace hipan
