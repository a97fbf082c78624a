// the high-level reward table (SPEC §5, paper Table "high-level rewards"):
// every term a pure function of one 10 hz step's quantities, the weights in
// yaml (configs/train/navigation-teacher.yaml, `rewards:`) beside the table's
// name, each term times dt (legged_gym's convention). r7 and r8 are body-tier
// surrogates (SPEC Departures 8).
#pragma once

#include <array>
#include <string>

#include "hipan/body/response.h"
#include "hipan/core/config.h"

namespace hipan {


// --- the terms, as in the table; each returns the unweighted value ---
/// r2: 1 / sqrt(eta), eta >= 1 the visits to the robot's xy cell (this step's included).
double reward_state_count(int visits);
/// r3: exp(-|v_des - ||v_xy||| / sigma), sigma = 0.3.
double reward_desired_speed(double v_des, double vx, double vy, double sigma = 0.3);
/// r3's v_des near a sub-goal (NavRewardConfig::speed_approach): min(v_des, rate d); rate 0 keeps v_des.
double approach_speed(double v_des, double distance, double rate);
/// r4: ||c_t - c_{t-1}||^2.
double reward_command_rate(const Command& c, const Command& c1);
/// r5: ||c_t - 2 c_{t-1} + c_{t-2}||^2.
double reward_smooth_command(const Command& c, const Command& c1, const Command& c2);
/// r6: ||c - [vx, vy, wz, h, roll]||_2 (the command against what the body achieved).
double reward_tracking_error(const Command& c, const Command& achieved);
/// r7 (body-tier surrogate): |v_z|^2 + ||w_xy||^2, from the body's vertical speed and its
/// roll and pitch rates.
double reward_body_velocity(double vz, double roll_rate, double pitch_rate);
/// r8 (body-tier surrogate): ||q - q0||^2, the low level's steady joint deviation in this posture.
double reward_nominal_posture(double joint_deviation_sq);
/// r1, r9, r10, r13: indicators (a sub-goal reached: within the curriculum's radius, 0.1 m by SPEC §5,
/// in order, decided by tasks/path_curriculum; a command beyond its §3 limit; a collision; a fall).
inline double reward_flag(bool flag) { return flag ? 1.0 : 0.0; }
/// r11 (ours, not in the paper's table; weight 0 keeps the table): progress, gamma Phi(s') - Phi(s)
/// with the potential Phi = -distance (Ng et al. 1999): d_before - gamma d_after. With gamma the
/// return's discount it is shaping and leaves the optimal policy alone; v1-v2f ran gamma = 1 on the
/// euclidean distance to the observed sub-goal, which is shaping plus a cost of (1 - gamma_ppo) d'
/// per step, the greed issue #44 measured. v3: the geodesic cost-to-go to the goal, the ppo's gamma.
double reward_progress(double distance_before, double distance_after, double gamma = 1.0);
/// r12 (ours, not in the paper's table; weight 0 keeps the table): the backward speed max(0, -vx)
/// in m/s. The student sees only ahead (the depth camera, SPEC §5) and the teacher's maps reach
/// 2 m ahead but 1 m behind; on the body tier, whose response is the same both ways, the first
/// teacher walked backwards most of the time (docs/navigation-teacher.md, "v2").
double reward_backward(double vx);
/// r13 (ours, not in the paper's table; weight 0 keeps the table): a fall, the step that ends the
/// episode in one (the body tier's measured hazard, or the physics tier's fallen trunk). The fall
/// is terminal, so without it a fall costs only the return it cuts short: early in training, when
/// that return is negative, falling pays (docs/history/training-log.md, "v2"); late, the teacher took a
/// measured 4-29 % of its benchmark episodes' falls for the postures that lower r8 (issue #20).

inline constexpr int kNumNavTerms = 13;
/// The terms' names, as logged and as keyed in yaml: "r1_goal_arrival", ...
const std::array<const char*, kNumNavTerms>& navigation_term_names();

/// What one step of one robot offers the reward.
struct NavStep {
  bool subgoal_reached{false};    // r1: this step reached the sub-goal it observed
  // r11's distance (NavRewardConfig::progress_geodesic): m, after and before the step, xy to the
  // sub-goal observed at the step's start, or the geodesic cost-to-go to the problem's goal
  double subgoal_distance{1e9};
  double subgoal_distance_before{1e9};
  int visits{1};                  // eta of the cell the body is in after the step
  double v_des{0.5};              // m/s, this episode's desired speed
  double approach_distance{1e9};  // m, xy, after the step, to the sub-goal observed at its start (r3's cap)
  Command cmd{}, cmd_prev{}, cmd_prev2{};  // the (clipped) commands c_t, c_{t-1}, c_{t-2}
  Command achieved{};                      // vx, vy, wz, h, roll after the step
  double vz{0}, roll_rate{0}, pitch_rate{0};
  double joint_deviation_sq{0};
  bool beyond_limit{false}, collision{false};
  bool fell{false};               // r13: this step ended the episode in a fall
};

struct NavRewardConfig {
  // the paper's table (high-level rewards), r1..r10, and ours r11 (progress), r12 (backward) and
  // r13 (fall): written once, in configs/rewards/navigation.yaml (paper())
  std::array<double, kNumNavTerms> weights{};
  double speed_sigma{0};       // r3's kernel
  // legged_gym multiplies every term by the policy step (here 0.1 s): returns of O(10), whose
  // value loss no longer swamps the policy's gradient under the shared gradient-norm clip
  bool scale_by_dt{true};
  double dt{0.1};              // s; the navigation task sets it to its body tier's step
  // r1 pays its weight per arrival, not times dt (issue #44: the table's 5.0 at each sub-goal, the
  // dominant reward under PGCL); v1-v2f scaled it with the rest (0.5 an arrival)
  bool arrival_scaled_by_dt{true};
  // r11's potential (issue #44): the geodesic cost-to-go to the problem's goal over the planner's
  // graph (true), or the euclidean distance to the observed sub-goal (v1-v2f); and its gamma, which
  // makes it shaping when it is the return's discount (the trainer holds them equal)
  bool progress_geodesic{false};
  double progress_gamma{1.0};
  // r3's v_des capped at speed_approach times the distance to the observed sub-goal (1/s; ours,
  // issue #44: the table pays v_des up to the point, so a teacher orbits it at speed rather than
  // stopping on it); 0 keeps the table
  double speed_approach{0};
  /// The table: configs/rewards/navigation.yaml, every weight required.
  static const NavRewardConfig& paper();
  /// paper(), with the fields `c` (a run's env.rewards) changes.
  static NavRewardConfig from_config(const ConfigReader& c);
  /// The weights and kernel `c` sets, over r's.
  static void read_table(const ConfigReader& c, NavRewardConfig& r);
};

struct NavReward {
  std::array<double, kNumNavTerms> terms{};  // weighted
  double total{0};
};
NavReward navigation_reward(const NavStep& s, const NavRewardConfig& c);

}  // namespace hipan
