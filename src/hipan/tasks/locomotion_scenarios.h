// scripted contact scenarios for a low-level policy (`hipan eval locomotion --scenarios`, issue
// #45): walking into a wall at several angles, brushing along one, crouching under a bar while
// walking. They measure what a navigator's knocks cost a walker: falls per case, split by cause
// (SimBatch's FallCause), and how often the body touched the obstacle. torch-free: the policy runs
// from its exported file, teacher or student.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "hipan/core/config.h"
#include "hipan/rl/policy_file.h"
#include "hipan/sim/sim_batch.h"
#include "hipan/tasks/locomotion.h"
#include "hipan/world/world.h"

namespace hipan {

/// configs/locomotion-scenarios.yaml.
struct ScenarioConfig {
  int robots{32};         // per case
  double seconds{8.0};    // the case's command held this long after the settle
  double settle_s{1.0};   // standing in the case's posture first
  double speed{0.5};      // m/s forward
  double jitter{0.05};    // m, on x and y at the start
  double jitter_yaw{3.0};  // deg
  double heading_gain{2.0};  // rad/s per rad of heading error: wz steers onto the case's line
  double max_turn{0.5};      // rad/s, |wz|
  double lookahead{1.0};     // m: the heading aims this far ahead on the line
  double heading_integral{1.0};  // rad/s per rad s: the integral term, which takes out a walker's yaw bias
  std::vector<double> wall_angles{0.0, 30.0, 60.0};  // deg between the heading and the wall's normal
  double wall_distance{1.0};                          // m, the body's front to the wall's face
  double brush_clearance{0.1};                        // m, the body's side to the face
  double brush_press{0.05};                           // m: the line steered to, the side this far into the wall
  double bar_underside{0.3};                          // m above the ground
  double bar_height_command{0.20};                    // m, the commanded h under it
  double bar_distance{1.0};                           // m, the body's front to the bar
  double bar_depth{0.2};                              // m along the walk

  static ScenarioConfig from_config(const ConfigReader& c);
  /// configs/locomotion-scenarios.yaml (its unknown fields checked).
  static ScenarioConfig load_default();
};

/// One case: where its robots start (before the jitter), heading, the command they hold (its wz
/// replaced each step by the steering onto the case's line).
struct ScenarioCase {
  std::string name;  // "wall 0 deg", "brush", "open ground", "bar"
  Vec2 start{0, 0};
  double yaw{0};
  Vec2 line_point{0, 0};  // the line steered along: through this point, in direction yaw
  std::array<double, kNumCommands> command{};  // vx, vy, wz, h, roll (the settle holds h and roll only)
  // the bar: the robot has passed it when its base is beyond this x (the bar's far face plus the
  // body's half length); other cases: none
  double pass_x{0};
  bool has_pass{false};
};

/// The scenarios' world: a flat 30 x 30 m ground, a wall (1 m high, 0.1 m thick, its face towards
/// -x at x = 15) and a bar (a floating box across the walk at x ~ 5), both over y in [2, 24].
World scenario_world(const ScenarioConfig& config);
/// The cases in that world: one per wall angle, the brush, the open ground (the control: the same
/// walk on free ground, y = 27, beyond the obstacles' ends), the bar.
std::vector<ScenarioCase> scenario_cases(const ScenarioConfig& config);

struct ScenarioResult {
  std::string name;
  int episodes{0};
  int falls{0};
  std::array<int, kNumFallCauses> causes{};  // falls per FallCause
  double contact_episodes{0};  // share of episodes whose body (not a foot) touched an obstacle
  double contact_steps{0};     // share of the walking steps with such a contact
  double walked_m{0};          // mean distance along the start heading, of the robots that stood
  double passed{-1};           // the bar: share of the episodes that passed it upright (-1: no bar)
  double fall_percent() const { return episodes ? 100.0 * falls / episodes : 0.0; }
};

/// The yaw rate that steers a robot at `xy` heading `yaw` onto the case's line: the heading aims at
/// the point `lookahead` ahead on the line; wz = heading_gain x the heading error + heading_integral
/// x its integral (kept in *integral over steps of dt; nullptr: none), bounded by max_turn.
double scenario_steering(const ScenarioCase& k, const ScenarioConfig& config, Vec2 xy, double yaw, double dt = 0,
                         double* integral = nullptr);

/// Runs every case's robots in one batch (their own mujoco data: they do not meet) under `dr`
/// (its pushes off) from `seed`.
std::vector<ScenarioResult> evaluate_scenarios(const PolicyFile& policy, const ScenarioConfig& config,
                                               const std::string& dr, uint64_t seed);

/// A markdown table of the results, a row per case.
std::string scenario_table(const std::vector<ScenarioResult>& results);

}  // namespace hipan
