#include "hipan/tasks/locomotion_scenarios.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/core/progress.h"
#include "hipan/core/rng.h"
#include "hipan/robot/robot_shape.h"
#include "hipan/tasks/locomotion_eval.h"

namespace hipan {

namespace {

constexpr double kDeg = kPi / 180.0;
constexpr double kWorld = 30.0;      // m, square
constexpr double kWallFace = 15.0;   // m: the wall's face (towards -x) at x = 15
constexpr double kWallHalf = 0.05;   // m, half its thickness
constexpr double kBarX = 5.0;        // m: the bar's near face at x = 5
constexpr double kSpan[2] = {2.0, 24.0};  // m: both span y in [2, 24]; the open ground's walk is at y = 27

}  // namespace

ScenarioConfig ScenarioConfig::from_config(const ConfigReader& c) {
  ScenarioConfig s;
  s.robots = static_cast<int>(c.get_int("robots", s.robots));
  s.seconds = c.get_double("seconds", s.seconds);
  s.settle_s = c.get_double("settle_s", s.settle_s);
  s.speed = c.get_double("speed", s.speed);
  s.jitter = c.get_double("jitter", s.jitter);
  s.jitter_yaw = c.get_double("jitter_yaw", s.jitter_yaw);
  s.heading_gain = c.get_double("heading_gain", s.heading_gain);
  s.max_turn = c.get_double("max_turn", s.max_turn);
  s.lookahead = c.get_double("lookahead", s.lookahead);
  s.heading_integral = c.get_double("heading_integral", s.heading_integral);
  if (!(s.heading_integral >= 0)) c.fail("heading_integral", "an integral gain >= 0");
  if (!(s.heading_gain >= 0) || !(s.max_turn >= 0)) c.fail("heading_gain", "heading_gain and max_turn >= 0");
  if (!(s.lookahead > 0)) c.fail("lookahead", "a lookahead > 0 m");
  if (s.robots < 1) c.fail("robots", "a positive number of robots per case");
  if (!(s.seconds > 0) || !(s.settle_s >= 0)) c.fail("seconds", "seconds > 0 and settle_s >= 0");
  if (!(s.jitter >= 0) || !(s.jitter_yaw >= 0)) c.fail("jitter", "jitter and jitter_yaw >= 0");
  if (c.has("wall")) {
    const ConfigReader w = c.child("wall");
    s.wall_angles = w.get_doubles("angles", s.wall_angles);
    s.wall_distance = w.get_double("distance", s.wall_distance);
    for (double a : s.wall_angles) {
      if (!(a >= 0 && a < 90)) w.fail("angles", "angles in [0, 90) degrees");
    }
    if (!(s.wall_distance >= 0)) w.fail("distance", "a distance >= 0 m");
  }
  if (c.has("brush")) {
    const ConfigReader b = c.child("brush");
    s.brush_clearance = b.get_double("clearance", s.brush_clearance);
    s.brush_press = b.get_double("press", s.brush_press);
    if (!(s.brush_clearance >= 0)) b.fail("clearance", "a clearance >= 0 m");
    if (!(s.brush_press >= 0)) b.fail("press", "a depth >= 0 m into the wall");
  }
  if (c.has("bar")) {
    const ConfigReader b = c.child("bar");
    s.bar_underside = b.get_double("underside", s.bar_underside);
    s.bar_height_command = b.get_double("height_command", s.bar_height_command);
    s.bar_distance = b.get_double("distance", s.bar_distance);
    s.bar_depth = b.get_double("depth", s.bar_depth);
    if (!(s.bar_underside > 0)) b.fail("underside", "a height > 0 m");
    if (!(s.bar_height_command > 0)) b.fail("height_command", "a commanded height > 0 m");
    if (!(s.bar_depth > 0) || !(s.bar_distance >= 0)) b.fail("depth", "depth > 0 m and distance >= 0 m");
  }
  return s;
}

ScenarioConfig ScenarioConfig::load_default() {
  const ConfigReader c = ConfigReader::load(config_dir() / "locomotion-scenarios.yaml");
  ScenarioConfig s = from_config(c);
  c.check_unknown();
  return s;
}

World scenario_world(const ScenarioConfig& c) {
  World w = make_flat_world({kWorld, kWorld});
  w.family = "scenarios";
  Box wall;
  wall.kind = BoxKind::kWall;
  const double mid = (kSpan[0] + kSpan[1]) / 2, half = (kSpan[1] - kSpan[0]) / 2;
  wall.center = Vec3(kWallFace + kWallHalf, mid, 0.5);
  wall.half_extents = Vec3(kWallHalf, half, 0.5);
  w.boxes.push_back(wall);
  Box bar;
  bar.kind = BoxKind::kFloating;
  bar.center = Vec3(kBarX + c.bar_depth / 2, mid, c.bar_underside + 0.05);
  bar.half_extents = Vec3(c.bar_depth / 2, half, 0.05);
  w.boxes.push_back(bar);
  return w;
}

std::vector<ScenarioCase> scenario_cases(const ScenarioConfig& c) {
  const RobotShapeConfig body;
  const double h0 = CurriculumConfig{}.start[3];  // the trained stance height (the sweeps' nominal)
  std::vector<ScenarioCase> out;
  for (double a : c.wall_angles) {
    // heading +x turned by a: the body's centre (half_length + distance) before the face
    ScenarioCase k;
    k.name = fmt::format("wall {:g} deg", a);
    k.start = {kWallFace - body.half_length - c.wall_distance, kWorld / 2};
    k.yaw = a * kDeg;
    k.line_point = k.start;
    k.command = {c.speed, 0, 0, h0, 0};
    out.push_back(k);
  }
  {
    // along the wall (heading +y, the wall on its right), its right side `clearance` from the
    // face, steered onto the line that puts that side `press` into it
    ScenarioCase k;
    k.name = "brush";
    k.start = {kWallFace - body.half_width - c.brush_clearance, 4.0};
    k.yaw = kPi / 2;
    k.line_point = {kWallFace - body.half_width + c.brush_press, 4.0};
    k.command = {c.speed, 0, 0, h0, 0};
    out.push_back(k);
  }
  {
    // the control: the same walk on open ground, far from both (the falls contact does not cause)
    ScenarioCase k;
    k.name = "open ground";
    k.start = {3.0, 27.0};
    k.yaw = 0;
    k.line_point = k.start;
    k.command = {c.speed, 0, 0, h0, 0};
    out.push_back(k);
  }
  {
    ScenarioCase k;
    k.name = "bar";
    k.start = {kBarX - body.half_length - c.bar_distance, kWorld / 2};
    k.yaw = 0;
    k.line_point = k.start;
    k.command = {c.speed, 0, 0, c.bar_height_command, 0};
    k.pass_x = kBarX + c.bar_depth + body.half_length;
    k.has_pass = true;
    out.push_back(k);
  }
  return out;
}

double scenario_steering(const ScenarioCase& k, const ScenarioConfig& c, Vec2 xy, double yaw, double dt,
                         double* integral) {
  const Vec2 dir{std::cos(k.yaw), std::sin(k.yaw)};
  const Vec2 rel = xy - k.line_point;
  const double left = dir.x() * rel.y() - dir.y() * rel.x();  // > 0: left of the line
  const double want = k.yaw + std::atan2(-left, c.lookahead);
  const double e = std::remainder(want - yaw, 2 * kPi);
  if (integral != nullptr && c.heading_integral > 0) {
    // the integral bounded to what max_turn can use (no wind-up)
    const double bound = c.max_turn / c.heading_integral;
    *integral = std::clamp(*integral + e * dt, -bound, bound);
  }
  const double i = integral != nullptr ? c.heading_integral * *integral : 0.0;
  return std::clamp(c.heading_gain * e + i, -c.max_turn, c.max_turn);
}

std::vector<ScenarioResult> evaluate_scenarios(const PolicyFile& policy, const ScenarioConfig& c,
                                               const std::string& dr, uint64_t seed) {
  const std::vector<ScenarioCase> cases = scenario_cases(c);
  const int per = c.robots, n = per * static_cast<int>(cases.size());
  LocomotionConfig lc = held_command_env(LocomotionConfig{}, policy);
  lc.world = std::make_shared<const World>(scenario_world(c));
  lc.dr_preset = dr;
  lc.pushes = false;
  lc.episode_s = c.settle_s + c.seconds + 1.0;  // the cases end by themselves, not by the env's clock
  LocomotionEnv env(lc, n, seed);
  policy.require_layout(env.obs_layout());
  const double dt = env.dt();
  Rng rng(seed, 0x5ce7);
  std::vector<Vec2> start(n);
  std::vector<double> heading(n);
  for (int i = 0; i < n; ++i) {
    const ScenarioCase& k = cases[i / per];
    start[i] = {k.start.x() + rng.uniform(-c.jitter, c.jitter), k.start.y() + rng.uniform(-c.jitter, c.jitter)};
    heading[i] = k.yaw + rng.uniform(-c.jitter_yaw, c.jitter_yaw) * kDeg;
    env.set_spawn_pose(i, start[i], heading[i]);
    const auto& cmd = k.command;
    env.hold_command(i, std::array<double, kNumCommands>{0, 0, 0, cmd[3], cmd[4]});
  }
  const int settle = static_cast<int>(std::lround(c.settle_s / dt));
  const int steps = settle + static_cast<int>(std::lround(c.seconds / dt));
  const int d = env.obs_layout().size();
  std::vector<float> obs(static_cast<size_t>(n) * d), act(static_cast<size_t>(n) * kNumJoints);
  std::vector<uint8_t> fell(n, 0), touched(n, 0);
  std::vector<FallCause> cause(n, FallCause::kNone);
  std::vector<int64_t> contact(n, 0), walking(n, 0);
  std::vector<double> integral(n, 0.0);  // the steering's heading-error integral
  StepResult res;
  Progress line("eval locomotion --scenarios", steps, "steps");
  for (int t = 0; t < steps; ++t) {
    if (t >= settle) {
      for (int i = 0; i < n; ++i) {
        // the case's command, wz steering onto its line
        const ScenarioCase& k = cases[i / per];
        auto cmd = k.command;
        const Vec3 p = env.sim().base_position(i);
        cmd[kCmdWz] = scenario_steering(k, c, {p.x(), p.y()}, env.sim().euler(i).z(), dt, &integral[i]);
        env.hold_command(i, cmd);
      }
    }
    policy_step(env, policy, obs, act, res);
    for (int i = 0; i < n; ++i) {
      if (fell[i]) continue;
      if (res.terminated[i]) {
        fell[i] = 1;
        cause[i] = env.last_fall_cause(i);
        continue;
      }
      const bool hit = env.sim().obstacle_collided(i);
      touched[i] |= hit;
      if (t >= settle) contact[i] += hit, ++walking[i];
    }
    line.advance(1);
  }
  line.finish();
  std::vector<ScenarioResult> out;
  for (size_t k = 0; k < cases.size(); ++k) {
    ScenarioResult r;
    r.name = cases[k].name;
    r.episodes = per;
    int64_t cs = 0, ws = 0, stood = 0, passed = 0;
    double walked = 0;
    for (int i = static_cast<int>(k) * per; i < static_cast<int>(k + 1) * per; ++i) {
      cs += contact[i], ws += walking[i];
      r.contact_episodes += touched[i];
      if (fell[i]) {
        ++r.falls;
        ++r.causes[static_cast<int>(cause[i])];
        continue;
      }
      const Vec3 p = env.sim().base_position(i);
      walked += (p.x() - start[i].x()) * std::cos(heading[i]) + (p.y() - start[i].y()) * std::sin(heading[i]);
      ++stood;
      passed += cases[k].has_pass && p.x() > cases[k].pass_x;
    }
    r.contact_episodes /= per;
    r.contact_steps = ws ? static_cast<double>(cs) / ws : 0.0;
    r.walked_m = stood ? walked / stood : 0.0;
    r.passed = cases[k].has_pass ? static_cast<double>(passed) / per : -1.0;
    out.push_back(r);
  }
  return out;
}

std::string scenario_table(const std::vector<ScenarioResult>& results) {
  std::string md =
      "| case | episodes | falls | of them: trunk contact / tipped (low, roll, pitch) / unstable | touched the obstacle "
      "| contact steps | walked (m) | passed the bar |\n|---|---|---|---|---|---|---|---|\n";
  for (const ScenarioResult& r : results) {
    const auto& k = r.causes;
    const int tipped = k[static_cast<int>(FallCause::kLow)] + k[static_cast<int>(FallCause::kRoll)] +
                       k[static_cast<int>(FallCause::kPitch)];
    md += fmt::format("| {} | {} | {:.1f} % | {} / {} / {} | {:.0f} % | {:.1f} % | {:.2f} | {} |\n", r.name, r.episodes,
                      r.fall_percent(), k[static_cast<int>(FallCause::kTrunkContact)], tipped,
                      k[static_cast<int>(FallCause::kUnstable)], 100 * r.contact_episodes, 100 * r.contact_steps,
                      r.walked_m, r.passed < 0 ? std::string("-") : fmt::format("{:.0f} %", 100 * r.passed));
  }
  return md;
}

}  // namespace hipan
