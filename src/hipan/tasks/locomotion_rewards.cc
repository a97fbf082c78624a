#include "hipan/tasks/locomotion_rewards.h"

#include <algorithm>
#include <cmath>

#include "hipan/core/squared.h"
#include "hipan/tasks/reward_table.h"

namespace hipan {

namespace {
double kernel(double err, double sigma, bool squared) {
  return std::exp(-(squared ? err * err : std::abs(err)) / sigma);
}
}  // namespace

double reward_velocity_tracking(double cvx, double cvy, double vx, double vy, double sigma, bool squared) {
  return kernel(std::hypot(cvx - vx, cvy - vy), sigma, squared);
}
double reward_yaw_rate_tracking(double cwz, double wz, double sigma, bool squared) {
  return kernel(cwz - wz, sigma, squared);
}

double reward_height_tracking(double ch, double h, double sigma, bool squared) { return kernel(ch - h, sigma, squared); }
double reward_roll_tracking(double cr, double r, double sigma, bool squared) { return kernel(cr - r, sigma, squared); }

double reward_action_rate(const JointVec& a, const JointVec& a1) { return squared_difference(a, a1); }

double reward_smooth_action(const JointVec& a, const JointVec& a1, const JointVec& a2) {
  return squared_second_difference(a, a1, a2);
}

double reward_body_orientation(double pitch) { return std::abs(pitch); }

double reward_body_velocity(double vz, double wx, double wy, double w8, double w9) {
  return w8 * vz * vz + w9 * (wx * wx + wy * wy);
}

double reward_smooth_joint(const JointVec& qd, const JointVec& qd_prev, double dt, double w10, double w11) {
  double v = 0, acc = 0;
  for (int j = 0; j < kNumJoints; ++j) {
    v += qd[j] * qd[j];
    const double a = (qd[j] - qd_prev[j]) / dt;
    acc += a * a;
  }
  return w10 * v + w11 * acc;
}

double reward_torque(const JointVec& tau) {
  double s = 0;
  for (double t : tau) s += t * t;
  return s;
}

double reward_feet_air_time(const std::array<double, kNumFeet>& air_time, const std::array<uint8_t, kNumFeet>& touchdown,
                            double cmd_vx, double cmd_vy, double target, double min_command) {
  if (std::hypot(cmd_vx, cmd_vy) <= min_command) return 0.0;
  double s = 0;
  for (int f = 0; f < kNumFeet; ++f) s += touchdown[f] ? air_time[f] - target : 0.0;
  return s;
}

const std::array<const char*, kNumLocoTerms>& locomotion_term_names() {
  static const std::array<const char*, kNumLocoTerms> names{
      "r1_velocity", "r2_yaw_rate", "r3_height", "r4_roll", "r5_action_rate", "r6_smooth_action",
      "r7_orientation", "r8_body_velocity", "r9_smooth_joint", "r10_torque", "r11_joint_limit", "r12_collision",
      "r13_feet_air_time"};
  return names;
}

namespace {
// the table's fields of `c` over r's
void read_loco_table(const ConfigReader& c, LocoRewardConfig& r) {
  const auto& names = locomotion_term_names();
  for (int k = 0; k < kNumLocoTerms; ++k) r.weights[k] = c.get_double(names[k], r.weights[k]);
  r.w8 = c.get_double("w8", r.w8);
  r.w9 = c.get_double("w9", r.w9);
  r.w10 = c.get_double("w10", r.w10);
  r.w11 = c.get_double("w11", r.w11);
  const std::vector<double> sg = c.get_doubles("sigma", {r.sigma.begin(), r.sigma.end()});
  if (sg.size() != 4 || *std::min_element(sg.begin(), sg.end()) <= 0) c.fail("sigma", "four positive kernel widths");
  std::copy(sg.begin(), sg.end(), r.sigma.begin());
}
}  // namespace

const LocoRewardConfig& LocoRewardConfig::paper() {
  static const LocoRewardConfig table = [] {
    std::vector<std::string> fields(locomotion_term_names().begin(), locomotion_term_names().end());
    fields.insert(fields.end(), {"w8", "w9", "w10", "w11", "sigma"});
    return load_reward_table<LocoRewardConfig>("locomotion", fields, read_loco_table);
  }();
  return table;
}

LocoRewardConfig LocoRewardConfig::from_config(const ConfigReader& c) {
  LocoRewardConfig r = paper();
  read_loco_table(c, r);
  r.squared_posture_kernels = c.get_bool("squared_posture_kernels", r.squared_posture_kernels);
  r.squared_tracking_kernels = c.get_bool("squared_tracking_kernels", r.squared_tracking_kernels);
  r.scale_by_dt = c.get_bool("scale_by_dt", r.scale_by_dt);
  r.only_positive = c.get_bool("only_positive", r.only_positive);
  r.penalty_start = c.get_positive("penalty_start", r.penalty_start);
  r.penalty_decay = c.get_positive("penalty_decay", r.penalty_decay);
  if (r.penalty_start > 1 || r.penalty_decay > 1) c.fail("penalty_start", "penalty_start and penalty_decay in (0, 1]");
  r.air_time_target = c.get_nonnegative("air_time_target", r.air_time_target);
  r.air_time_min_command = c.get_nonnegative("air_time_min_command", r.air_time_min_command);
  r.joint_limit_tolerance = c.get_nonnegative("joint_limit_tolerance", r.joint_limit_tolerance);
  return r;
}

double penalty_scale(const LocoRewardConfig& c, int64_t steps) {
  return std::pow(c.penalty_start, std::pow(c.penalty_decay, static_cast<double>(steps) / 24.0));
}

LocoReward locomotion_reward(const LocoStep& s, const LocoRewardConfig& c, double penalty) {
  std::array<double, kNumLocoTerms> raw{
      reward_velocity_tracking(s.cmd[0], s.cmd[1], s.v_body[0], s.v_body[1], c.sigma[0], c.squared_tracking_kernels),
      reward_yaw_rate_tracking(s.cmd[2], s.w_body[2], c.sigma[1], c.squared_tracking_kernels),
      reward_height_tracking(s.cmd[3], s.height, c.sigma[2], c.squared_posture_kernels),
      reward_roll_tracking(s.cmd[4], s.roll, c.sigma[3], c.squared_posture_kernels),
      reward_action_rate(s.action, s.action_prev),
      reward_smooth_action(s.action, s.action_prev, s.action_prev2),
      reward_body_orientation(s.pitch),
      reward_body_velocity(s.v_body[2], s.w_body[0], s.w_body[1], c.w8, c.w9),
      reward_smooth_joint(s.qd, s.qd_prev, c.dt, c.w10, c.w11),
      reward_torque(s.torque),
      reward_indicator(s.joint_limit),
      reward_indicator(s.collision),
      reward_feet_air_time(s.air_time, s.touchdown, s.cmd[0], s.cmd[1], c.air_time_target, c.air_time_min_command)};
  LocoReward out;
  const double scale = c.scale_by_dt ? c.dt : 1.0;
  for (int k = 0; k < kNumLocoTerms; ++k) {
    out.terms[k] = c.weights[k] * raw[k] * scale * (is_penalty_term(k) ? penalty : 1.0);
    out.total += out.terms[k];
  }
  if (c.only_positive) out.total = std::max(0.0, out.total);
  return out;
}

}  // namespace hipan
