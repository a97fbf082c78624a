#include "hipan/tasks/navigation_rewards.h"

#include <algorithm>
#include <cmath>

#include "hipan/core/squared.h"
#include "hipan/tasks/reward_table.h"

namespace hipan {

double reward_state_count(int visits) { return 1.0 / std::sqrt(static_cast<double>(std::max(visits, 1))); }

double reward_desired_speed(double v_des, double vx, double vy, double sigma) {
  return std::exp(-std::abs(v_des - std::hypot(vx, vy)) / sigma);
}

double reward_command_rate(const Command& c, const Command& c1) { return squared_difference(c, c1); }

double reward_smooth_command(const Command& c, const Command& c1, const Command& c2) {
  return squared_second_difference(c, c1, c2);
}

double reward_tracking_error(const Command& c, const Command& achieved) {
  return std::sqrt(squared_difference(c, achieved));
}

double reward_body_velocity(double vz, double roll_rate, double pitch_rate) {
  return vz * vz + roll_rate * roll_rate + pitch_rate * pitch_rate;
}

double reward_nominal_posture(double joint_deviation_sq) { return joint_deviation_sq; }

double reward_progress(double before, double after, double gamma) { return before - gamma * after; }

double reward_backward(double vx) { return std::max(0.0, -vx); }

const std::array<const char*, kNumNavTerms>& navigation_term_names() {
  static const std::array<const char*, kNumNavTerms> names{
      "r1_goal_arrival", "r2_state_count",   "r3_desired_speed",  "r4_command_rate",  "r5_smooth_command",
      "r6_tracking_error", "r7_body_velocity", "r8_nominal_posture", "r9_command_limit", "r10_collision",
      "r11_progress", "r12_backward", "r13_fall"};
  return names;
}

const NavRewardConfig& NavRewardConfig::paper() {
  static const NavRewardConfig table = [] {
    std::vector<std::string> fields(navigation_term_names().begin(), navigation_term_names().end());
    fields.push_back("speed_sigma");
    return load_reward_table<NavRewardConfig>("navigation", fields, read_table);
  }();
  return table;
}

NavRewardConfig NavRewardConfig::from_config(const ConfigReader& c) {
  NavRewardConfig r = paper();
  read_table(c, r);
  r.scale_by_dt = c.get_bool("scale_by_dt", r.scale_by_dt);
  r.arrival_scaled_by_dt = c.get_bool("arrival_scaled_by_dt", r.arrival_scaled_by_dt);
  const std::string potential = c.get_string("progress_potential", r.progress_geodesic ? "geodesic" : "euclidean");
  if (potential != "geodesic" && potential != "euclidean") {
    c.fail("progress_potential", "geodesic (the cost-to-go to the goal) or euclidean (to the observed sub-goal)");
  }
  r.progress_geodesic = potential == "geodesic";
  r.progress_gamma = c.get_positive("progress_gamma", r.progress_gamma);
  r.speed_approach = c.get_nonnegative("speed_approach", r.speed_approach);
  if (r.progress_gamma > 1) c.fail("progress_gamma", "a discount in (0, 1], the ppo's gamma for shaping");
  return r;
}

void NavRewardConfig::read_table(const ConfigReader& c, NavRewardConfig& r) {
  const auto& names = navigation_term_names();
  for (int k = 0; k < kNumNavTerms; ++k) r.weights[k] = c.get_double(names[k], r.weights[k]);
  r.speed_sigma = c.get_positive("speed_sigma", r.speed_sigma);
}

double approach_speed(double v_des, double distance, double rate) {
  return rate > 0 ? std::min(v_des, rate * distance) : v_des;
}

NavReward navigation_reward(const NavStep& s, const NavRewardConfig& c) {
  const double v_des = approach_speed(s.v_des, s.approach_distance, c.speed_approach);
  const std::array<double, kNumNavTerms> raw{reward_flag(s.subgoal_reached),
                                             reward_state_count(s.visits),
                                             reward_desired_speed(v_des, s.achieved[0], s.achieved[1], c.speed_sigma),
                                             reward_command_rate(s.cmd, s.cmd_prev),
                                             reward_smooth_command(s.cmd, s.cmd_prev, s.cmd_prev2),
                                             reward_tracking_error(s.cmd, s.achieved),
                                             reward_body_velocity(s.vz, s.roll_rate, s.pitch_rate),
                                             reward_nominal_posture(s.joint_deviation_sq),
                                             reward_flag(s.beyond_limit),
                                             reward_flag(s.collision),
                                             reward_progress(s.subgoal_distance_before, s.subgoal_distance,
                                                             c.progress_gamma),
                                             reward_backward(s.achieved[0]),
                                             reward_flag(s.fell)};
  NavReward out;
  const double scale = c.scale_by_dt ? c.dt : 1.0;
  for (int k = 0; k < kNumNavTerms; ++k) {
    out.terms[k] = c.weights[k] * raw[k] * (k == 0 && !c.arrival_scaled_by_dt ? 1.0 : scale);
    out.total += out.terms[k];
  }
  return out;
}

}  // namespace hipan
