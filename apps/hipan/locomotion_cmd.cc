// hipan eval locomotion | hipan eval reward-margin | hipan play locomotion
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <sstream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "hipan/core/config.h"
#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/rl/policy_file.h"
#include "hipan/tasks/locomotion_eval.h"
#include "hipan/tasks/locomotion_scenarios.h"
#include "hipan/tier/physics_tier.h"
#include "hipan/viz/plot.h"

namespace hipan::cli {

namespace fs = std::filesystem;

namespace {

struct MarginArgs {
  std::string policy, config{"configs/train/locomotion-teacher.yaml"}, out;
  std::vector<double> commands{0.5, 1.0};
  std::vector<double> turns, heights;
  double height_speed{0.5};
  int robots{64};
  double seconds{10};
  int64_t seed{5};
  bool json{false};
};

struct LocoArgs {
  std::string policy, dr{"test"}, out, cmd{"0.5,0,0,0.28,0"}, posture_into, roll_rate_into;
  int episodes{32};
  int64_t seed{12345};
  double seconds{10};
  bool json{false}, calibrate{false}, scenarios{false}, episodes_set{false};
};

const std::array<const char*, kNumCommands> kUnits{"m/s", "m/s", "rad/s", "m", "rad"};

// the motion estimator's error for the response file: the last row's motion_rmse/* of the
// student's training metrics beside the policy (student-metrics.csv of a shipped model, metrics.csv
// of a run folder); false when there is none
bool read_motion_estimate_error(const fs::path& policy, ResponseModel& m) {
  for (const char* name : {"student-metrics.csv", "metrics.csv"}) {
    const fs::path csv = policy.parent_path() / name;
    std::ifstream in(csv);
    std::string header, line, last;
    if (!in || !std::getline(in, header)) continue;
    while (std::getline(in, line)) {
      if (!line.empty()) last = line;
    }
    auto split = [](const std::string& text) {
      std::vector<std::string> f;
      std::stringstream ss(text);
      for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
      return f;
    };
    const std::vector<std::string> keys = split(header), values = split(last);
    const std::array<const char*, 5> channels{"motion_rmse/vx", "motion_rmse/vy", "motion_rmse/vz", "motion_rmse/h",
                                              "motion_rmse/roll"};
    std::array<double, 5> e{};
    int found = 0;
    for (size_t i = 0; i < keys.size() && i < values.size(); ++i) {
      for (int k = 0; k < 5; ++k) {
        if (keys[i] == channels[k] && !values[i].empty()) e[k] = std::stod(values[i]), ++found;
      }
    }
    if (found != 5) continue;
    m.motion_estimate_error = e;
    m.motion_estimate_source = fmt::format("{}, last row, motion_rmse/*", csv.string());
    return true;
  }
  return false;
}


// the contact scenarios (issue #45): a row per case into OUT/scenarios.{json,md}
void run_scenarios(const LocoArgs& a, const PolicyFile& policy) {
  ScenarioConfig sc = ScenarioConfig::load_default();
  if (a.episodes_set) sc.robots = a.episodes;
  if (!a.out.empty()) require_writable_output(fs::path(a.out) / "scenarios.json");
  const std::vector<ScenarioResult> rs = evaluate_scenarios(policy, sc, a.dr, static_cast<uint64_t>(a.seed));
  nlohmann::json j = {{"policy", a.policy}, {"dr", a.dr}, {"seed", a.seed}, {"robots_per_case", sc.robots},
                      {"cases", nlohmann::json::array()}};
  for (const ScenarioResult& r : rs) {
    nlohmann::json causes;
    for (int k = 1; k < kNumFallCauses; ++k) causes[fall_cause_name(static_cast<FallCause>(k))] = r.causes[k];
    j["cases"].push_back({{"case", r.name}, {"episodes", r.episodes}, {"falls", r.falls},
                          {"fall_percent", r.fall_percent()}, {"fall_causes", causes},
                          {"contact_episodes", r.contact_episodes}, {"contact_steps", r.contact_steps},
                          {"walked_m", r.walked_m}, {"passed", r.passed}});
  }
  const std::string md = fmt::format("Contact scenarios of {} ({} preset, pushes off, seed {}; "
                                     "configs/locomotion-scenarios.yaml)\n\n",
                                     a.policy, a.dr, a.seed) +
                         scenario_table(rs);
  if (!a.out.empty()) {
    fs::create_directories(a.out);
    write_json_atomic(fs::path(a.out) / "scenarios.json", j);
    write_file_atomic(fs::path(a.out) / "scenarios.md", md);
  }
  std::cout << (a.json ? j.dump() + "\n" : md);
}

void run_eval(const LocoArgs& a) {
  check_dr_preset(a.dr);
  const PolicyFile policy = PolicyFile::load(a.policy);
  if (a.scenarios) {
    if (a.calibrate || !a.posture_into.empty() || !a.roll_rate_into.empty()) {
      throw UsageError("--scenarios: alone, not with --calibrate, --calibrate-posture or --calibrate-roll-rate");
    }
    run_scenarios(a, policy);
    return;
  }
  LocoEvalConfig c;
  c.dr = a.dr;
  c.episodes = a.episodes;
  c.seed = static_cast<uint64_t>(a.seed);
  if (a.calibrate || !a.posture_into.empty() || !a.roll_rate_into.empty()) c.calibration = CalibrationConfig::load_default();
  const auto& names = command_channel_names();
  if (!a.roll_rate_into.empty()) {
    // the roll-rate sweep alone, written into an existing response file (all else kept)
    if (a.calibrate || !a.posture_into.empty()) {
      throw UsageError("--calibrate-roll-rate: alone, not with --calibrate or --calibrate-posture");
    }
    ResponseModel m = ResponseModel::load(a.roll_rate_into);
    require_writable_output(a.roll_rate_into);
    m.roll_rate = calibrate_roll_rate(policy, c);
    m.save(a.roll_rate_into);
    std::cout << fmt::format("wrote the roll-rate hazard of {} into {}:", a.policy, a.roll_rate_into);
    for (size_t k = 0; k < m.roll_rate.rates.size(); ++k) {
      std::cout << fmt::format(" {} rad/s {:.3f} falls/s;", m.roll_rate.rates[k], m.roll_rate.fall_rate[k]);
    }
    std::cout << "\n";
    return;
  }
  if (!a.posture_into.empty()) {
    // the posture sweep alone, written into an existing response file (its channels kept)
    if (a.calibrate) throw UsageError("--calibrate-posture and --calibrate: one at a time (--calibrate runs both)");
    ResponseModel m = ResponseModel::load(a.posture_into);
    require_writable_output(a.posture_into);
    m.posture = calibrate_posture(policy, c);
    m.save(a.posture_into);
    std::cout << fmt::format("wrote the posture table of {} into {}\n", a.policy, a.posture_into);
    return;
  }
  if (a.calibrate) {
    if (a.out.empty()) throw UsageError("--calibrate needs --out FILE.yaml");
    require_writable_output(a.out);
    CalibrationCurves curves;
    ResponseModel m = calibrate_locomotion(policy, c, &curves);
    m.posture = calibrate_posture(policy, c);
    m.roll_rate = calibrate_roll_rate(policy, c);
    if (!read_motion_estimate_error(a.policy, m)) {
      std::cerr << fmt::format("no motion_rmse/* beside {} (student-metrics.csv or metrics.csv): the body tier's "
                               "x_m_hat will be the true x_m\n",
                               a.policy);
    }
    m.save(a.out);
    std::vector<Panel> panels;
    for (int k = 0; k < kNumCommands; ++k) {
      Panel p;
      p.title = fmt::format("{} step responses", names[k]);
      p.x_label = "s after the step";
      p.y_label = fmt::format("{} ({})", names[k], kUnits[k]);
      for (const auto& [v, ys] : curves.responses[k]) {
        Series s;
        s.label = fmt::format("cmd {:.2f}", v);
        for (size_t i = 0; i < ys.size(); ++i) s.x.push_back((i + 1) * curves.dt), s.y.push_back(ys[i]);
        p.series.push_back(s);
      }
      panels.push_back(p);
    }
    const fs::path png = fs::path(a.out).replace_extension(".png");
    write_panels_png(panels, 3, "closed-loop step responses of " + a.policy, png);
    std::cout << fmt::format("wrote {} and {}\n", a.out, png.string());
    return;
  }
  if (!a.out.empty()) require_writable_output(fs::path(a.out) / "results.json");
  const LocoEvalResult r = evaluate_locomotion(policy, c);
  nlohmann::json j;
  for (int k = 0; k < kNumCommands; ++k) j["rmse"][names[k]] = r.rmse[k];
  for (int k = 0; k < kNumCommands; ++k) j["gain"][names[k]] = r.gain[k];
  for (int k = 0; k < kNumCommands; ++k) j["gain_by_side"][names[k]] = {r.gain_by_side[k][0], r.gain_by_side[k][1]};
  j["fall_rate"] = r.fall_rate;
  j["collision_rate"] = r.collision_rate;
  j["power_w"] = r.power_w;
  j["episodes"] = r.episodes;
  j["dr"] = a.dr;
  for (int k = 0; k < kNumCommands; ++k) j["ranges"][names[k]] = {r.ranges[k][0], r.ranges[k][1]};
  std::string md = fmt::format("| policy | dr | vx (m/s) | vy (m/s) | wz (rad/s) | h (m) | roll (rad) | falls | collisions | power (W) |\n"
                               "|---|---|---|---|---|---|---|---|---|---|\n"
                               "| {} | {} | {:.3f} | {:.3f} | {:.3f} | {:.4f} | {:.3f} | {:.1f} % | {:.2f} % | {:.0f} |\n",
                               fs::path(a.policy).filename().string(), a.dr, r.rmse[0], r.rmse[1], r.rmse[2], r.rmse[3],
                               r.rmse[4], 100 * r.fall_rate, 100 * r.collision_rate, r.power_w);
  // the gain shows what the rmse hides: a policy that ignores a channel has the commands' rms as its rmse
  md += fmt::format("\nGain (slope of achieved on commanded; 1 tracks, 0 ignores): vx {:.2f}, vy {:.2f}, wz {:.2f}, "
                    "h {:.2f}, roll {:.2f}\n",
                    r.gain[0], r.gain[1], r.gain[2], r.gain[3], r.gain[4]);
  md += "By side of the nominal command (below / above):";
  for (int k = 0; k < kNumCommands; ++k) {
    md += fmt::format("{} {} {:.2f} / {:.2f}", k ? "," : "", names[k], r.gain_by_side[k][0], r.gain_by_side[k][1]);
  }
  md += "\n";
  // where the falls happened: the channel each fallen episode's hold varied, and its value
  std::array<int, kNumCommands> by_channel{};
  j["falls"] = nlohmann::json::array();
  for (const auto& f : r.falls) {
    ++by_channel[f.channel];
    j["falls"].push_back({{"t", f.t}, {"channel", names[f.channel]}, {"command", f.command}});
  }
  if (!r.falls.empty()) {
    md += fmt::format("\nFalls by the held channel ({} of {} episodes): vx {}, vy {}, wz {}, h {}, roll {}\n",
                      r.falls.size(), r.episodes, by_channel[0], by_channel[1], by_channel[2], by_channel[3],
                      by_channel[4]);
  }
  if (!a.out.empty()) {
    fs::create_directories(a.out);
    write_json_atomic(fs::path(a.out) / "results.json", j);
    write_file_atomic(fs::path(a.out) / "table.md", md);
    std::string csv = "vx_cmd,vy_cmd,wz_cmd,h_cmd,roll_cmd,vx,vy,wz,h,roll\n";
    for (const auto& h : r.holds) {
      csv += fmt::format("{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f}\n", h.command[0],
                         h.command[1], h.command[2], h.command[3], h.command[4], h.achieved[0], h.achieved[1],
                         h.achieved[2], h.achieved[3], h.achieved[4]);
    }
    write_file_atomic(fs::path(a.out) / "holds.csv", csv);
    std::vector<Panel> panels;
    for (int k = 0; k < kNumCommands; ++k) {
      Panel p;
      p.title = fmt::format("{}: RMSE {:.3f} {}, gain {:.2f} ({:.2f} / {:.2f})", names[k], r.rmse[k], kUnits[k], r.gain[k],
                            r.gain_by_side[k][0], r.gain_by_side[k][1]);
      p.x_label = fmt::format("commanded {} ({})", names[k], kUnits[k]);
      p.y_label = "achieved (mean of the hold)";
      Series ideal{"ideal", {r.ranges[k][0], r.ranges[k][1]}, {r.ranges[k][0], r.ranges[k][1]}};
      Series pts{"holds", {}, {}, true};
      for (const auto& h : r.holds) {
        if (h.channel == k) pts.x.push_back(h.command[k]), pts.y.push_back(h.achieved[k]);
      }
      p.series = {ideal, pts};
      panels.push_back(p);
    }
    write_panels_png(panels, 3, "tracking of " + a.policy + " (" + a.dr + " preset)", fs::path(a.out) / "tracking.png");
  }
  if (a.json) {
    std::cout << j.dump() << "\n";
  } else {
    std::cout << md;
  }
}

void run_play(const LocoArgs& a) {
  check_dr_preset(a.dr);
  require_writable_output(fs::path(a.out) / "trajectory.csv");
  std::array<double, kNumCommands> cmd{};
  {
    std::vector<double> v;
    size_t at = 0;
    while (at <= a.cmd.size()) {
      const size_t comma = std::min(a.cmd.find(',', at), a.cmd.size());
      try {
        v.push_back(std::stod(a.cmd.substr(at, comma - at)));
      } catch (const std::exception&) {
        throw UsageError("--cmd: five numbers vx,vy,wz,h,roll, not '" + a.cmd + "'");
      }
      at = comma + 1;
    }
    if (v.size() != kNumCommands) throw UsageError("--cmd: five numbers vx,vy,wz,h,roll, not '" + a.cmd + "'");
    std::copy(v.begin(), v.end(), cmd.begin());
  }
  const PolicyFile policy = PolicyFile::load(a.policy);
  const auto rows = play_locomotion(policy, cmd, a.seconds, a.dr, static_cast<uint64_t>(a.seed));
  fs::create_directories(a.out);
  std::string csv = "t,x,y,z,roll,pitch,yaw,h,vx,vy,wz\n";
  for (const auto& r : rows) {
    csv += fmt::format("{:.2f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f}\n", r[0], r[1], r[2],
                       r[3], r[4], r[5], r[6], r[7], r[8], r[9], r[10]);
  }
  write_file_atomic(fs::path(a.out) / "trajectory.csv", csv);
  Series side{"base", {}, {}}, top{"base", {}, {}}, h{"h", {}, {}}, hc{"commanded", {}, {}}, roll{"roll", {}, {}},
      rc{"commanded", {}, {}};
  for (const auto& r : rows) {
    side.x.push_back(r[1]), side.y.push_back(r[3]);
    top.x.push_back(r[1]), top.y.push_back(r[2]);
    h.x.push_back(r[0]), h.y.push_back(r[7]), hc.x.push_back(r[0]), hc.y.push_back(cmd[kCmdHeight]);
    roll.x.push_back(r[0]), roll.y.push_back(r[4]), rc.x.push_back(r[0]), rc.y.push_back(cmd[kCmdRoll]);
  }
  const std::vector<Panel> panels{{"side view", "x (m)", "z (m)", {side}},
                                  {"top view", "x (m)", "y (m)", {top}},
                                  {"body height", "t (s)", "h (m)", {h, hc}},
                                  {"roll", "t (s)", "roll (rad)", {roll, rc}}};
  write_panels_png(panels, 2, fmt::format("{} holding c = [{}]", a.policy, a.cmd), fs::path(a.out) / "play.png");
  const bool fell = !rows.empty() && rows.back()[0] + 0.01 < a.seconds;
  std::cout << fmt::format("{:.1f} s{}: travelled {:.2f} m; wrote {}/trajectory.csv and {}/play.png\n",
                           rows.empty() ? 0.0 : rows.back()[0], fell ? " (fell)" : "",
                           rows.empty() ? 0.0 : std::hypot(rows.back()[1] - rows.front()[1], rows.back()[2] - rows.front()[2]),
                           a.out, a.out);
}

void run_margin(const MarginArgs& a) {
  const PolicyFile policy = PolicyFile::load(a.policy);
  if (!ConfigReader::exists(a.config)) throw UsageError("--config: " + a.config + " does not exist");
  const ConfigReader reader = ConfigReader::load(a.config);
  if (reader.get_string("task", "") != "locomotion") {
    throw UsageError("--config: " + a.config + " is not a low-level training config (its task is not locomotion)");
  }
  const LocomotionConfig env = LocomotionConfig::from_config(reader.child("env"));
  MarginConfig mc;
  mc.commands = a.commands;
  mc.turns = a.turns;
  for (double h : a.heights) {
    if (!(h > 0.0 && h < 0.5)) throw UsageError(fmt::format("--heights: {} is not a stance height in (0, 0.5) m", h));
  }
  mc.heights = a.heights;
  mc.height_speed = a.height_speed;
  mc.robots = a.robots;
  mc.seconds = a.seconds;
  mc.seed = static_cast<uint64_t>(a.seed);
  if (!a.out.empty()) require_writable_output(fs::path(a.out) / "margins.json");
  const std::vector<MarginRow> rows = reward_margins(policy, env, mc);
  nlohmann::json j = {{"policy", a.policy}, {"config", a.config}, {"robots", a.robots}, {"seconds", a.seconds},
                      {"seed", a.seed}, {"rows", nlohmann::json::array()}};
  auto sum_of = [](const std::map<std::string, double>& m, std::initializer_list<const char*> keys) {
    double s = 0;
    for (const char* k : keys) s += m.count(k) ? m.at(k) : 0.0;
    return s;
  };
  std::string md =
      "| ground | held | total: moving / standing | margin | r1 velocity | r2 yaw rate | r3 + r4 posture | r5-r12 penalties |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (const MarginRow& r : rows) {
    j["rows"].push_back({{"ground", r.terrain ? "terrain" : "flat"},
                         {"command", r.command},
                         {"turn", r.turn},
                         {"height", r.height},
                         {"achieved_height", r.achieved_height},
                         {"walking", r.walking},
                         {"standing", r.standing},
                         {"margin", r.margin()}});
    auto cell = [&](std::initializer_list<const char*> keys) {
      return fmt::format("{:.4f} / {:.4f}", sum_of(r.walking, keys), sum_of(r.standing, keys));
    };
    const std::string held = r.height != 0.0 ? fmt::format("h {:.2f} m at vx {:.2f} (held {:.3f})", r.height, r.command, r.achieved_height)
                             : r.turn != 0.0 ? fmt::format("wz {:.2f} rad/s", r.turn)
                                             : fmt::format("vx {:.2f} m/s", r.command);
    md += fmt::format("| {} | {} | {} | {:+.0f} % | {} | {} | {} | {} |\n", r.terrain ? "terrain" : "flat", held,
                      cell({"total"}), 100 * r.margin(), cell({"r1_velocity"}), cell({"r2_yaw_rate"}),
                      cell({"r3_height", "r4_roll"}),
                      cell({"r5_action_rate", "r6_smooth_action", "r7_orientation", "r8_body_velocity", "r9_smooth_joint",
                            "r10_torque", "r11_joint_limit", "r12_collision"}));
  }
  if (!a.out.empty()) {
    write_json_atomic(fs::path(a.out) / "margins.json", j);
    write_file_atomic(fs::path(a.out) / "margins.md", md);
  }
  if (a.json) {
    std::cout << j.dump() << "\n";
  } else {
    std::cout << md;
  }
}

}  // namespace

void add_locomotion_commands(CLI::App& app, CLI::App& eval, Action& action) {
  auto ea = std::make_shared<LocoArgs>();
  CLI::App* ev = eval.add_subcommand("locomotion", "a low-level policy: held-command tracking, falls, collisions, power");
  ev->add_option("--policy", ea->policy, "exported policy (policy.safetensors)")->required();
  ev->add_option("--dr", ea->dr, "randomisation preset: train, test (default) or none");
  ev->add_option("--episodes", ea->episodes, "20 s episodes (one robot each)")->check(CLI::PositiveNumber);
  ev->add_option("--seed", ea->seed, "evaluation seed")->check(CLI::NonNegativeNumber);
  ev->add_option("--out", ea->out, "output directory (with --calibrate: the response yaml)");
  ev->add_flag("--json", ea->json, "print one json object");
  ev->add_flag("--calibrate", ea->calibrate,
               "measure the step responses and the posture sweep and write the body tier's response model");
  ev->add_option("--calibrate-posture", ea->posture_into,
                 "measure the posture sweep only (r8's ||q - q0||^2, the fall hazard, the reach) into this response file");
  ev->add_option("--calibrate-roll-rate", ea->roll_rate_into,
                 "measure the roll-rate sweep only (the body tier's hazard of changing the roll) into this response file");
  ev->add_flag("--scenarios", ea->scenarios,
               "the contact scenarios instead (configs/locomotion-scenarios.yaml): walking into a wall at 0, 30 and 60 "
               "deg, brushing along it, crouching under a bar; --episodes sets the robots per case");
  ev->callback([ea, ev, &action] {
    ea->episodes_set = ev->count("--episodes") > 0;
    action = [ea] { run_eval(*ea); };
  });
  auto ma = std::make_shared<MarginArgs>();
  CLI::App* mg = eval.add_subcommand(
      "reward-margin", "what a training config's reward pays a low-level policy for walking a held command, against "
                       "standing still under it (flat ground and the terrain)");
  mg->add_option("--policy", ma->policy, "exported low-level policy")->required();
  mg->add_option("--config", ma->config, "training config whose env (rewards, terrain, physics, preset) is measured");
  mg->add_option("--commands", ma->commands, "held forward speeds, m/s (default 0.5 1.0)")->delimiter(',');
  mg->add_option("--turns", ma->turns, "held yaw rates turned on the spot, rad/s (default none)")->delimiter(',');
  mg->add_option("--heights", ma->heights,
                 "held stance heights, m, walked at --height-speed against walking it tall (default none)")
      ->delimiter(',');
  mg->add_option("--height-speed", ma->height_speed, "forward speed of the height rows, m/s (default 0.5)");
  mg->add_option("--robots", ma->robots, "robots per run")->check(CLI::PositiveNumber);
  mg->add_option("--seconds", ma->seconds, "how long each run holds its command")->check(CLI::PositiveNumber);
  mg->add_option("--seed", ma->seed, "seed")->check(CLI::NonNegativeNumber);
  mg->add_option("--out", ma->out, "output directory (margins.json, margins.md)");
  mg->add_flag("--json", ma->json, "print one json object");
  mg->callback([ma, &action] { action = [ma] { run_margin(*ma); }; });
  CLI::App* play = app.add_subcommand("play", "run a policy and draw what it did");
  play->require_subcommand(1);
  auto pa = std::make_shared<LocoArgs>();
  CLI::App* pl = play->add_subcommand("locomotion", "one robot holding a command: trajectory.csv and play.png");
  pl->add_option("--policy", pa->policy, "exported policy")->required();
  pl->add_option("--cmd", pa->cmd, "vx,vy,wz,h,roll (default 0.5,0,0,0.28,0)");
  pl->add_option("--seconds", pa->seconds, "how long")->check(CLI::PositiveNumber);
  pl->add_option("--dr", pa->dr, "randomisation preset (default test)");
  pl->add_option("--seed", pa->seed, "seed")->check(CLI::NonNegativeNumber);
  pl->add_option("--out", pa->out, "output directory")->required();
  pl->callback([pa, &action] { action = [pa] { run_play(*pa); }; });
}

}  // namespace hipan::cli
