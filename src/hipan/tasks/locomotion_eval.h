// evaluating a low-level policy (`hipan eval locomotion`, `hipan play
// locomotion`): held-command sweeps with tracking rmse, falls, collisions and
// power; closed-loop step responses per command channel, fitted to the body
// tier's response model (`--calibrate`, SPEC Departures 2). torch-free: the
// policy runs from its exported file.
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "hipan/body/response.h"
#include "hipan/rl/policy_file.h"
#include "hipan/tasks/locomotion.h"

namespace hipan {

/// How `eval locomotion --calibrate` measures the low level (SPEC Departures 2 and 8: the body
/// tier's dynamics, r8's surrogate and its fall hazard), from configs/calibration.yaml.
struct CalibrationConfig {
  // the step responses: each channel stepped from the nominal command after rest_s, followed for step_s
  double rest_s{2.0}, step_s{4.0};
  int step_robots{8};
  std::vector<double> step_sizes{1.0 / 3, 2.0 / 3, 1.0};  // shares of the reached range, on each side
  double accel_margin{1.5};  // the acceleration bound: the mean response's steepest slope times this
  // the posture sweep: a grid of commanded (h, roll), each held by posture_robots for hold_s
  std::vector<double> heights{0.10, 0.16, 0.22, 0.28, 0.34, 0.40};
  std::vector<double> rolls{-1.0, -2.0 / 3, -1.0 / 3, 0.0, 1.0 / 3, 2.0 / 3, 1.0};
  int posture_robots{8};
  double hold_s{6.0}, settle_s{2.0};
  // while holding it walks and turns at random moderate speeds, a share of the robots standing
  double stand_share{0.25};
  std::array<double, 2> vx{-0.3, 0.8}, wz{-1.0, 1.0};
  // the roll-rate sweep: per rate, roll_rate_robots sweep their roll command between -+roll_amplitude
  // at that rate (0: held at one end), at the nominal height, walking and turning as above
  std::vector<double> roll_rates{0.0, 1.0, 2.0, 4.0, 8.0};
  double roll_amplitude{0.67};
  int roll_rate_robots{16};
  double roll_rate_hold_s{10.0};

  static CalibrationConfig from_config(const ConfigReader& c);
  /// configs/calibration.yaml (its unknown fields checked).
  static CalibrationConfig load_default();
};

struct LocoEvalConfig {
  std::string dr{"test"};   // the randomisation preset (pushes included)
  int episodes{32};         // one robot per episode, run as one batch
  uint64_t seed{12345};     // held-out: not a training seed
  double episode_s{20.0};   // the 20 s episodes
  double hold_s{5.0};       // each command is held this long
  double settle_s{1.5};     // tracking is measured after this much of each hold
  CalibrationConfig calibration;
};

struct HoldRecord {
  std::array<double, kNumCommands> command{}, achieved{};  // achieved: the mean after settling
  int channel{0};  // the channel this hold varied (the others at the nominal command)
};

/// Channel k's gains over the holds that varied it: the least-squares slope of achieved on
/// commanded, and the slopes through the nominal command of the holds below and above it (0 where
/// there are none).
struct HoldGains {
  double overall{0}, below{0}, above{0};
};
HoldGains hold_gains(const std::vector<HoldRecord>& holds, int k, double nominal);

struct FallRecord {
  double t{0};     // s into the episode
  int channel{0};  // the channel the hold varied when the robot fell
  std::array<double, kNumCommands> command{};
};

struct LocoEvalResult {
  std::array<double, kNumCommands> rmse{};  // vx, vy (m/s), wz (rad/s), h (m), roll (rad)
  // per channel, the least-squares slope of achieved on commanded over the holds that varied it:
  // 1 tracks, 0 ignores the command (a standing policy's rmse is just the commands' rms)
  std::array<double, kNumCommands> gain{};
  // the same per side of the nominal command (below, above), as slopes through the nominal: a walker
  // fast backwards and slow forwards has a fair overall gain and a low one above (v8i: 0.80 overall,
  // forwards saturating at 0.2 m/s; docs/history/training-log.md)
  std::array<std::array<double, 2>, kNumCommands> gain_by_side{};
  double fall_rate{0};       // share of episodes with a fall
  double collision_rate{0};  // share of steps with a non-foot contact
  double power_w{0};         // mean mechanical power sum |tau qdot|
  int episodes{0};
  std::array<std::array<double, 2>, kNumCommands> ranges{};
  std::vector<HoldRecord> holds;
  std::vector<FallRecord> falls;  // one per fallen episode: which held command it fell under
};

/// `c` for a policy that holds commands set from outside: no curricula, no resampling, the policy's
/// gait prior, and the student's history when the policy is a student.
LocomotionConfig held_command_env(LocomotionConfig c, const PolicyFile& policy);

/// One policy step of every robot: observe, the policy's mean action (robots in parallel), step.
/// obs and act are scratch of num_envs x obs_dim and num_envs x 12.
void policy_step(LocomotionEnv& env, const PolicyFile& policy, std::vector<float>& obs, std::vector<float>& act,
                 StepResult& res);

/// The sweep: each hold varies one channel uniformly over its reached range, the others at the
/// nominal command (the curriculum's start, 0, 0, 0, 0.28, 0); channels take turns. Flat ground, the preset's pushes.
LocoEvalResult evaluate_locomotion(const PolicyFile& policy, const LocoEvalConfig& config);

/// Step responses per channel at several command sizes, fitted to delay, tau, gain and noise.
struct CalibrationCurves {
  double dt{0.02};
  // per channel, per size: the commanded value and the mean response over the robots
  std::array<std::vector<std::pair<double, std::vector<double>>>, kNumCommands> responses;
};
ResponseModel calibrate_locomotion(const PolicyFile& policy, const LocoEvalConfig& config, CalibrationCurves* curves);

/// The posture sweep (SPEC Departures 8: r8's and the fall hazard's source on the body tier): per
/// commanded (h, roll) of the calibration's grid, its posture_robots step to it from standing and
/// hold it for hold_s while walking and turning at random moderate speeds (by default vx ~
/// U[-0.3, 0.8] m/s, wz ~ U[-1, 1] rad/s, a quarter standing), no randomisation, no pushes.
/// Measures the steady ||q - q0||^2, the falls per second and the posture reached.
PostureTable calibrate_posture(const PolicyFile& policy, const LocoEvalConfig& config);
/// The roll-rate sweep (no randomisation, flat ground): the falls per second at each commanded roll
/// rate (the body tier's hazard of changing the roll, RollRateHazard).
RollRateHazard calibrate_roll_rate(const PolicyFile& policy, const LocoEvalConfig& config);

/// What the reward pays for walking (issue #19, docs/history/training-log.md "v8j"): robots hold a forward
/// command for `seconds` and walk it; against that, the same robots standing still (the command zero
/// for the policy and its gait prior), with r1 as standing earns it against the held speed (zero
/// velocity; the standing run's own speed is a few mm/s). The env is the training config's (its
/// rewards, terrain, physics and preset) with the curricula off and the penalties at full weight (the
/// penalty curriculum's end, k = 1); flat ground, then the terrain's
/// levels 0..max_level. Per term, the mean reward per robot step; "total" is the clipped sum PPO sees.
/// Turn rows do the same for a yaw rate held on the spot: standing earns r2 against it. Height rows
/// hold a stance height while walking `height_speed` forwards, against walking it at the nominal
/// height: the tall walk earns r3 against the held height (issue #45: r3's pull for a crouch).
struct MarginConfig {
  std::vector<double> commands{0.5, 1.0};  // m/s forward
  std::vector<double> turns;               // rad/s: held yaw rates turned on the spot, against standing (issue #45: r2's pull)
  std::vector<double> heights;             // m: held stance heights, walked at height_speed, against walking tall
  double height_speed{0.5};                // m/s forward in the height rows
  int robots{64};
  double seconds{10.0};
  uint64_t seed{5};
  int max_level{1};  // on the terrain, robots at levels 0..max_level
};
struct MarginRow {
  bool terrain{false};
  double command{0};  // m/s forward held, or
  double turn{0};     // rad/s held (a turn row: command 0)
  double height{0};   // m held (a height row: command height_speed, against the tall walk in `standing`)
  double achieved_height{0};  // m: the mean stance height the policy held in `walking`
  std::map<std::string, double> walking, standing;  // reward term -> mean per step, and "total"
  double margin() const;                            // walking / standing - 1, of the totals
};
std::vector<MarginRow> reward_margins(const PolicyFile& policy, const LocomotionConfig& training_env,
                                      const MarginConfig& config);

/// One robot holding `command` for `seconds` on flat ground (or a world file at `at`); rows of
/// t, x, y, z, roll, pitch, yaw, h, vx, vy, wz.
std::vector<std::array<double, 11>> play_locomotion(const PolicyFile& policy, const std::array<double, kNumCommands>& command,
                                                    double seconds, const std::string& dr, uint64_t seed);

}  // namespace hipan
