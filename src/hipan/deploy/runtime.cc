#include "hipan/deploy/runtime.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "hipan/core/error.h"
#include "hipan/robot/obs_layout.h"

namespace hipan {

namespace {
bool finite(double x) { return std::isfinite(x); }
template <size_t N>
bool finite(const std::array<double, N>& a) {
  return std::all_of(a.begin(), a.end(), [](double x) { return std::isfinite(x); });
}
}  // namespace

RuntimeConfig RuntimeConfig::from_config(const ConfigReader& c) {
  RuntimeConfig r;
  r.tick_hz = c.get_positive("tick_hz", r.tick_hz);
  r.low_level_every = static_cast<int>(c.get_int("low_level_every", r.low_level_every));
  r.high_level_every = static_cast<int>(c.get_int("high_level_every", r.high_level_every));
  if (r.low_level_every < 1) c.fail("low_level_every", "a positive number of ticks");
  if (r.high_level_every < r.low_level_every || r.high_level_every % r.low_level_every != 0) {
    c.fail("high_level_every", "a multiple of low_level_every (the high level's step on a low-level step)");
  }
  r.goal_radius = c.get_positive("goal_radius", r.goal_radius);
  r.max_goal_distance = c.get_positive("max_goal_distance", r.max_goal_distance);
  r.time_base = c.get_positive("time_base", r.time_base);
  r.time_per_m = c.get_nonnegative("time_per_m", r.time_per_m);
  r.odometry_stale_s = c.get_positive("odometry_stale_s", r.odometry_stale_s);
  // the safety layer's bounds: its own file's unless this block gives them
  r.safety = c.has("safety") ? SafetyConfig::from_config(c.child("safety")) : SafetyConfig::load_default();
  c.check_unknown();
  return r;
}

RuntimeConfig RuntimeConfig::load_default() {
  return from_config(ConfigReader::load(config_dir() / "deploy" / "runtime.yaml"));
}

const char* goal_status_name(GoalStatus s) {
  switch (s) {
    case GoalStatus::kIdle: return "idle";
    case GoalStatus::kNavigating: return "navigating";
    case GoalStatus::kReached: return "reached";
    case GoalStatus::kTimedOut: return "timed-out";
    case GoalStatus::kStopped: return "stopped";
  }
  return "?";
}

OnboardRuntime::OnboardRuntime(const RuntimeConfig& config, LowLevelController controller,
                               std::unique_ptr<HighLevelPolicy> policy, const RobotSpec& robot)
    : config_(config),
      controller_(std::move(controller)),
      policy_(std::move(policy)),
      robot_(robot),
      safety_(config.safety, robot),
      o_p_(proprioception_layout().size()),
      offsets_(kNumJoints) {
  require(controller_.size() == 1 && controller_.policy() != nullptr, "OnboardRuntime",
          "a low-level controller of one robot with its student policy");
  require(policy_ != nullptr, "OnboardRuntime", "a high-level policy");
  command_ = previous_command_ = {0, 0, 0, robot_.nominal_height, 0};
}

void OnboardRuntime::refuse(const std::string& what, const InputCheck& why) {
  ++status_.refused_inputs;
  status_.last_refusal = fmt::format("{}: {}", what, why.reason);
}

void OnboardRuntime::on_joints(const std::array<double, kNumJoints>& q, const std::array<double, kNumJoints>& qd,
                               const std::array<double, kNumFeet>& foot_force, double stamp, double at) {
  if (!finite(q) || !finite(qd) || !finite(foot_force)) return refuse("joint state", InputCheck::refuse("not finite"));
  const InputCheck order = joints_order_.accept(stamp);
  if (!order.ok) return refuse("joint state", order);
  measured_.q = q, measured_.qd = qd, measured_.foot_force = foot_force;
  joints_at_ = at;
}

void OnboardRuntime::on_imu(double roll, double pitch, const std::array<double, 3>& angular_velocity, double stamp,
                            double at) {
  if (!finite(roll) || !finite(pitch) || !finite(angular_velocity)) return refuse("imu", InputCheck::refuse("not finite"));
  const InputCheck order = imu_order_.accept(stamp);
  if (!order.ok) return refuse("imu", order);
  measured_.roll = roll, measured_.pitch = pitch, measured_.angular_velocity = angular_velocity;
  imu_at_ = at;
}

void OnboardRuntime::on_depth(const std::vector<float>& metres, int width, int height, double stamp, double at) {
  if (width < 1 || height < 1 || metres.size() != static_cast<size_t>(width) * height) {
    return refuse("depth", InputCheck::refuse(fmt::format("{} values for a {} x {} image", metres.size(), width, height)));
  }
  if (depth_width_ > 0 && (width != depth_width_ || height != depth_height_)) {
    return refuse("depth", InputCheck::refuse(fmt::format("the image changed size from {} x {} to {} x {}", depth_width_,
                                                          depth_height_, width, height)));
  }
  const InputCheck order = depth_order_.accept(stamp);
  if (!order.ok) return refuse("depth", order);
  depth_.assign(metres.begin(), metres.end());
  depth_width_ = width, depth_height_ = height;
  depth_at_ = at;
}

void OnboardRuntime::on_odometry(double x, double y, double yaw, const std::array<double, 3>& velocity_body,
                                 double stamp, double at) {
  if (!finite(x) || !finite(y) || !finite(yaw) || !finite(velocity_body)) {
    return refuse("odometry", InputCheck::refuse("not finite"));
  }
  const InputCheck order = odometry_order_.accept(stamp);
  if (!order.ok) return refuse("odometry", order);
  odom_x_ = x, odom_y_ = y, odom_yaw_ = yaw, velocity_body_ = velocity_body;
  odometry_at_ = at;
}

InputCheck OnboardRuntime::set_goal(Vec2 goal, double at) {
  InputCheck check = odometry_at_ < 0 || at - odometry_at_ > config_.odometry_stale_s
                         ? InputCheck::refuse("no fresh odometry to place it")
                         : check_goal(goal, {odom_x_, odom_y_}, config_.max_goal_distance);
  if (!check.ok) {
    refuse("goal", check);
    return check;
  }
  goal_ = goal;
  goal_set_at_ = at;
  goal_deadline_ = at + config_.time_base + config_.time_per_m * (goal - Vec2(odom_x_, odom_y_)).norm();
  status_.goal = GoalStatus::kNavigating, status_.reason.clear();
  policy_->reset({odom_x_, odom_y_, odom_yaw_}, goal);
  high_level_first_ = true;
  return check;
}

void OnboardRuntime::stop(const std::string& reason) { end_goal(GoalStatus::kStopped, reason); }

void OnboardRuntime::end_goal(GoalStatus status, const std::string& reason) {
  if (status_.goal != GoalStatus::kNavigating && status != GoalStatus::kStopped) return;
  status_.goal = status, status_.reason = reason;
  command_ = {0, 0, 0, robot_.nominal_height, 0};  // a stand in the nominal posture
}

void OnboardRuntime::high_level_step(double now) {
  command_at_ = now;  // the runtime's own stand counts as a command when no goal is pursued
  if (status_.goal != GoalStatus::kNavigating) return;
  // a paused high level stands, the goal kept: its reason is the status's
  auto pause = [&](const std::string& why) {
    status_.reason = why;
    command_ = {0, 0, 0, command_[3], command_[4]};
  };
  if (odometry_at_ < 0 || now - odometry_at_ > config_.odometry_stale_s) return pause("odometry stale: standing");
  if (depth_at_ < 0 || now - depth_at_ > config_.safety.depth_stale_s) return pause("depth stale: standing");
  const Vec2 here{odom_x_, odom_y_};
  const double distance = (goal_ - here).norm();
  if (distance <= config_.goal_radius) return end_goal(GoalStatus::kReached, fmt::format("within {:.2f} m", distance));
  if (now > goal_deadline_) return end_goal(GoalStatus::kTimedOut, fmt::format("{:.1f} m short", distance));
  status_.reason.clear();
  // what the robot knows of itself: odometry's pose and velocity, the imu, the low level's x_m_hat
  HighLevelFrame f;
  f.time = now - goal_set_at_;
  TierState& s = f.input.state;
  const std::array<float, 5>& m = controller_.motion_estimate(0);
  s.x = odom_x_, s.y = odom_y_, s.yaw = odom_yaw_;
  s.vx = velocity_body_[0], s.vy = velocity_body_[1], s.vz = velocity_body_[2];
  s.wx = measured_.angular_velocity[0], s.wy = measured_.angular_velocity[1], s.wz = measured_.angular_velocity[2];
  s.roll = measured_.roll, s.pitch = measured_.pitch;
  s.height = m[3] > 0 ? m[3] : robot_.nominal_height;
  s.z = s.height;  // the ground here at z = 0; the goal's ground taken as the same
  if (high_level_first_) previous_command_ = stand_command(s), high_level_first_ = false;
  f.input.previous = previous_command_;
  f.input.goal_body = goal_in_body(s, {goal_.x(), goal_.y(), 0.0});
  std::copy(m.begin(), m.end(), f.input.motion.begin());
  f.depth = depth_.data(), f.width = depth_width_, f.height = depth_height_;
  f.odom_x = odom_x_, f.odom_y = odom_y_, f.odom_yaw = odom_yaw_;
  const auto t0 = std::chrono::steady_clock::now();
  const Command c = policy_->act(f);
  const double compute = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (latency_s_.size() < kLatencySteps) latency_s_.push_back(0), compute_s_.push_back(0);
  latency_s_[latency_next_] = now - depth_at_ + compute, compute_s_[latency_next_] = compute;
  latency_next_ = (latency_next_ + 1) % kLatencySteps;
  ++status_.high_level_steps;
  if (!std::all_of(c.begin(), c.end(), [](double x) { return std::isfinite(x); })) {
    refuse("high-level command", InputCheck::refuse("not finite"));
    return pause("the high level's command was not finite: standing");
  }
  command_ = previous_command_ = c;
}

void OnboardRuntime::low_level_step() {
  write_robot_proprioception(measured_, previous_action_, o_p_.data());
  if (!controller_started_) {
    controller_.reset(0, 0.0, o_p_.data());
    controller_started_ = true;
  }
  controller_.act(0, o_p_.data(), command_, offsets_.data());
  for (int j = 0; j < kNumJoints; ++j) {
    previous_action_[j] = offsets_[j];
    target_[j] = robot_.q0[j] + robot_.action_scale * offsets_[j];
  }
  ++status_.low_level_steps;
}

LatencySummary OnboardRuntime::latency() const {
  LatencySummary out;
  out.steps = static_cast<int>(latency_s_.size());
  if (latency_s_.empty()) return out;
  auto quantiles = [](std::vector<double> v, double& median, double& p99) {
    std::sort(v.begin(), v.end());
    median = 1e3 * v[v.size() / 2];
    p99 = 1e3 * v[std::min(v.size() - 1, static_cast<size_t>(std::ceil(0.99 * v.size())) - 1)];
  };
  quantiles(latency_s_, out.median_ms, out.p99_ms);
  quantiles(compute_s_, out.compute_median_ms, out.compute_p99_ms);
  return out;
}

const JointCommand& OnboardRuntime::tick(double now) {
  // nothing is commanded before the robot has been measured: the soft start begins where it stands
  if (joints_at_ < 0 || imu_at_ < 0) {
    out_.send = false;
    status_.safety_reason = "waiting for the joint state and the imu";
    return out_;
  }
  if (status_.ticks % config_.high_level_every == 0) high_level_step(now);
  if (status_.ticks % config_.low_level_every == 0) low_level_step();
  ++status_.ticks;
  SafetyInput in;
  in.now = now;
  in.q = measured_.q, in.qd = measured_.qd;
  in.roll = measured_.roll, in.pitch = measured_.pitch;
  in.joints_at = joints_at_, in.imu_at = imu_at_, in.command_at = command_at_;
  // the camera's watchdog guards a pursued goal; standing idle needs no depth
  in.depth_at = status_.goal == GoalStatus::kNavigating ? depth_at_ : now;
  in.has_target = controller_started_;
  in.target = target_;
  const SafetyOutput& s = safety_.step(in);
  status_.safety = s.mode, status_.safety_reason = s.reason;
  status_.command = command_;
  out_.q = s.target, out_.kp = s.kp, out_.kd = s.kd, out_.send = s.send;
  return out_;
}

}  // namespace hipan
