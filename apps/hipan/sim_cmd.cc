// hipan sim stand | hipan sim trot | hipan world export-mjcf
#include <fmt/format.h>

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/core/math.h"
#include "hipan/plan/planner.h"
#include "hipan/sim/scripted_gait.h"
#include "hipan/sim/sim_batch.h"
#include "hipan/world/family.h"
#include "hipan/world/world_io.h"

namespace hipan::cli {

namespace fs = std::filesystem;

namespace {

// a standing place near the world's centre (the planner's standing cells)
Vec2 central_standing_place(const World& w) {
  const Planner planner(w);
  const Vec2 mid = 0.5 * w.size;
  double best = 1e18;
  Vec2 at = mid;
  for (int c : planner.standing_cells()) {
    const Vec2 p = planner.cell_center(c);
    if ((p - mid).norm() < best) best = (p - mid).norm(), at = p;
  }
  if (best > 1e17) throw Error("the world has no free standing place for the robot");
  return at;
}

struct StandArgs {
  std::string world{"flat"}, dr{"none"}, trajectory, config, cone;
  double impratio{0};
  int iterations{0};
  double seconds{10};
  int robots{1};
  int64_t seed{0};
  bool json{false};
  bool trot{false};  // sim trot: play the gait below instead of holding q0
  TrotGait gait;
  std::array<double, 3> planar{0.5, 0.0, 0.0};  // the trot's command (vx, vy, wz)
};

std::array<double, 3> parse_planar(const std::string& text) {
  std::array<double, 3> v{};
  char c1 = 0, c2 = 0;
  std::istringstream in(text);
  if (!(in >> v[0] >> c1 >> v[1] >> c2 >> v[2]) || c1 != ',' || c2 != ',' || !(in >> std::ws).eof()) {
    throw UsageError("--cmd: expected vx,vy,wz (m/s, m/s, rad/s), got '" + text + "'");
  }
  return v;
}

void run_stand(const StandArgs& a) {
  if (!a.trajectory.empty()) require_writable_output(a.trajectory);
  const DomainRandomization dr = DomainRandomization::load(config_dir() / "sim" / "domain_randomization.yaml", a.dr);
  World world;
  Vec2 spawn(0, 0);
  const bool flat = a.world == "flat";
  if (!flat) {
    world = load_world(a.world);
    spawn = central_standing_place(world);
  }
  SimConfig config = SimConfig::load(a.config.empty() ? config_dir() / "sim" / "sim.yaml" : std::filesystem::path(a.config));
  if (!a.cone.empty()) config.solver.cone = a.cone;
  if (a.impratio > 0) config.solver.impratio = a.impratio;
  if (a.iterations > 0) config.solver.iterations = a.iterations;
  const auto model = SimModel::build(flat ? nullptr : &world, config.solver);
  SimBatch sim(*model, a.robots, static_cast<uint64_t>(a.seed), config, dr);
  const double ground = flat ? 0.0 : world.ground_height(spawn.x(), spawn.y());
  std::vector<int> all;
  for (int i = 0; i < a.robots; ++i) {
    sim.set_spawn(i, {spawn.x(), spawn.y(), ground + 0.32}, 0.0);
    all.push_back(i);
  }
  sim.reset(all);
  const double policy_dt = config.decimation * config.solver.timestep;
  const int steps = static_cast<int>(std::lround(a.seconds / policy_dt));
  std::vector<float> actions(static_cast<size_t>(a.robots) * kNumJoints, 0.0f);
  const double scale = RobotSpec::go1().action_scale;
  double sum = 0, sum2 = 0, contacts = 0;
  std::vector<Vec3> settled(a.robots, Vec3::Zero());
  std::vector<double> yaw_settled(a.robots, 0.0), yaw(a.robots, 0.0);  // unwrapped
  double settled_at = 0;
  // the thighs' achieved swing (the actuation check): per robot and thigh, min and max after 1 s
  std::vector<std::array<double, 2>> thigh(static_cast<size_t>(a.robots) * kNumFeet, {1e9, -1e9});
  int64_t samples = 0, falls = 0;
  std::vector<uint8_t> fallen(a.robots, 0);
  std::string csv = "step,time_s,robot,x,y,z,roll,pitch,yaw";
  for (int j = 0; j < kNumJoints; ++j) csv += "," + RobotSpec::go1().joint_names[j];
  csv += "\n";
  const auto start = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; ++s) {
    if (a.trot)
      for (int i = 0; i < a.robots; ++i) a.gait.actions(s * policy_dt, a.planar, scale, &actions[static_cast<size_t>(i) * kNumJoints]);
    sim.step(actions);
    if (s * policy_dt <= 1.0 && (s + 1) * policy_dt > 1.0) {
      for (int i = 0; i < a.robots; ++i) settled[i] = sim.base_position(i), yaw_settled[i] = yaw[i];
      settled_at = (s + 1) * policy_dt;
    }
    for (int i = 0; i < a.robots; ++i) {
      if (sim.fell(i) && !fallen[i]) fallen[i] = 1, ++falls;
      yaw[i] += std::remainder(sim.euler(i).z() - yaw[i], 2 * kPi);
      // statistics after one second of settling
      if ((s + 1) * policy_dt > 1.0) {
        const double h = sim.base_height(i);
        sum += h, sum2 += h * h, ++samples;
        for (double f : sim.foot_forces(i)) contacts += f > 1.0;
        for (int leg = 0; leg < kNumFeet; ++leg) {
          const double q = sim.data(i)->qpos[model->index().qpos[3 * leg + 1]];
          auto& r = thigh[static_cast<size_t>(i) * kNumFeet + leg];
          r[0] = std::min(r[0], q), r[1] = std::max(r[1], q);
        }
      }
      if (!a.trajectory.empty()) {
        const Vec3 p = sim.base_position(i), e = sim.euler(i);
        csv += fmt::format("{},{:.3f},{},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f}", s, (s + 1) * policy_dt, i, p.x(),
                           p.y(), p.z(), e.x(), e.y(), e.z());
        const mjData* d = sim.data(i);
        for (int j = 0; j < kNumJoints; ++j) csv += fmt::format(",{:.5f}", d->qpos[model->index().qpos[j]]);
        csv += "\n";
      }
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double mean = samples ? sum / samples : 0, var = samples ? sum2 / samples - mean * mean : 0;
  // mean planar speed after the first second, along the robot's start heading (+x) and across it
  // and the creep: the mean planar distance moved after it (issue #18's bound: 1 cm standing)
  double vx = 0, vy = 0, wz = 0, creep = 0;
  const double window = steps * policy_dt - settled_at;
  if (window > 0) {
    for (int i = 0; i < a.robots; ++i) {
      const Vec3 d = sim.base_position(i) - settled[i];
      vx += d.x() / window / a.robots, vy += d.y() / window / a.robots;
      creep += std::hypot(d.x(), d.y()) / a.robots;
      wz += (yaw[i] - yaw_settled[i]) / window / a.robots;
    }
  }
  double swing = 0;  // mean achieved thigh swing, peak to peak (rad)
  for (const auto& r : thigh) swing += std::max(0.0, r[1] - r[0]) / static_cast<double>(thigh.size());
  const double physics_steps = static_cast<double>(steps) * config.decimation * a.robots;
  if (!a.trajectory.empty()) write_file_atomic(a.trajectory, csv);
  const nlohmann::json out = {{"world", a.world},
                              {"robots", a.robots},
                              {"seconds", a.seconds},
                              {"dr", a.dr},
                              {"base_height_mean", mean},
                              {"base_height_std", std::sqrt(std::max(0.0, var))},
                              {"feet_in_contact_mean", samples ? contacts / samples : 0},
                              {"forward_velocity", vx},
                              {"lateral_velocity", vy},
                              {"yaw_rate", wz},
                              {"creep_m", creep},
                              {"thigh_swing", swing},
                              {"falls", falls},
                              {"instabilities", sim.instabilities()},
                              {"physics_steps_per_s", physics_steps / wall}};
  if (a.json) {
    std::cout << out.dump() << "\n";
  } else {
    const double commanded = 2 * std::min(a.gait.max_swing, a.gait.stride * std::abs(a.planar[0]));
    const std::string swung =
        a.trot ? fmt::format(", {:.3f} rad/s yaw, thigh swing {:.2f} of {:.2f} rad ({:.0f} %)", wz, swing, commanded,
                             commanded > 0 ? 100 * swing / commanded : 0.0)
               : "";
    std::cout << fmt::format(
        "{} {} s on {}: base height {:.4f} +- {:.4f} m, {:.2f} feet in contact, {:.3f} m/s forward, "
        "{:.3f} m/s sideways{}, {} falls, {} instabilities, {:.0f} physics steps/s\n",
        a.trot ? "trot" : "stand", a.seconds, a.world, mean, std::sqrt(std::max(0.0, var)),
        samples ? contacts / samples : 0, vx, vy, swung, falls, sim.instabilities(), physics_steps / wall);
  }
}

}  // namespace

void run_sim_serve(const std::vector<std::string>& args) {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const fs::path serve = self.parent_path() / "hipan_sim_serve";
  if (ec || !fs::exists(serve)) {
    throw UsageError(fmt::format("sim serve needs ROS 1: the build found no roscpp, so {} was not built (scripts/setup "
                                 "installs libroscpp-dev and the message packages; then scripts/build)",
                                 serve.string()));
  }
  std::vector<std::string> words{serve.string()};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  execv(serve.c_str(), argv.data());
  throw Error(fmt::format("sim serve: could not run {} ({})", serve.string(), std::strerror(errno)));
}

namespace {
void add_serve_command(CLI::App* sim, Action& action) {
  auto* serve = sim->add_subcommand(
      "serve", "a simulated Go1 behind a robot's ROS topics, for the robot node hipan_ros (sim-to-sim; "
               "docs/deployment.md). Its options: hipan sim serve -- --help");
  // main hands `hipan sim serve ...` to run_sim_serve before parsing; this entry lists it in the help
  serve->allow_extras();
  serve->callback([&action, serve] {
    const std::vector<std::string> args = serve->remaining();
    action = [args] { run_sim_serve(args); };
  });
}
}  // namespace

void add_sim_commands(CLI::App& app, Action& action) {
  CLI::App* sim = app.add_subcommand("sim", "the go1 in mujoco");
  sim->require_subcommand(1);
  const auto common = [](CLI::App* c, StandArgs& a) {
    c->add_option("--world", a.world, "world file, or 'flat' (default)");
    c->add_option("--seconds", a.seconds, "simulated seconds (default 10)")->check(CLI::PositiveNumber);
    c->add_option("--robots", a.robots, "robots in the batch (default 1)")->check(CLI::Range(1, 4096));
    c->add_option("--dr", a.dr, "domain randomisation preset: none, train, test (default none)");
    c->add_option("--seed", a.seed, "seed")->check(CLI::NonNegativeNumber);
    c->add_option("--trajectory", a.trajectory, "write base pose and joints per policy step (csv)");
    c->add_flag("--json", a.json, "print one json object");
    c->add_option("--config", a.config, "sim yaml (default configs/sim/sim.yaml)");
    c->add_option("--cone", a.cone, "override the friction cone: elliptic or pyramidal")
        ->check(CLI::IsMember({"pyramidal", "elliptic"}));
    c->add_option("--impratio", a.impratio, "override mujoco's impratio")->check(CLI::PositiveNumber);
    c->add_option("--iterations", a.iterations, "override the solver iterations")->check(CLI::PositiveNumber);
  };
  auto* stand = sim->add_subcommand("stand", "hold q0 with the pd controller and report the base height");
  auto a = std::make_shared<StandArgs>();
  common(stand, *a);
  stand->callback([&action, a] { action = [a] { run_stand(*a); }; });
  auto* trot = sim->add_subcommand(
      "trot", "play an open-loop trot through the pd controller and report the speed it reaches (an actuation check)");
  auto t = std::make_shared<StandArgs>();
  t->trot = true;
  common(trot, *t);
  auto cmd = std::make_shared<std::string>("0.5,0,0");
  trot->add_option("--cmd", *cmd, "the trot's planar command vx,vy,wz (default 0.5,0,0)");
  trot->add_option("--frequency", t->gait.frequency, "strides per second (default 2)")->check(CLI::PositiveNumber);
  trot->add_option("--calf", t->gait.calf, "calf fold at mid-swing, rad (default 1.1)")->check(CLI::Range(0.0, 1.3));
  trot->add_option("--stride", t->gait.stride, "thigh swing, rad per m/s (default 1)")->check(CLI::Range(0.0, 3.0));
  trot->add_option("--lateral", t->gait.lateral, "hip swing, rad per m/s of vy (default 0)")->check(CLI::Range(-3.0, 3.0));
  trot->add_option("--turn", t->gait.turn, "m: a leg strides for vx -+ turn * wz (default 0.13)")->check(CLI::Range(0.0, 1.0));
  trot->add_option("--max-swing", t->gait.max_swing, "bound on each swing, rad (default 0.6)")->check(CLI::Range(0.0, 1.0));
  trot->callback([&action, t, cmd] {
    action = [t, cmd] {
      t->planar = parse_planar(*cmd);
      run_stand(*t);
    };
  });
  add_serve_command(sim, action);
}

void add_export_mjcf_command(CLI::App& world_app, Action& action) {
  auto* exp = world_app.add_subcommand("export-mjcf", "write the world and the go1 as a mujoco scene");
  auto world = std::make_shared<std::string>(), out = std::make_shared<std::string>();
  exp->add_option("world", *world, "world file")->required();
  exp->add_option("--out", *out, "scene xml (a terrain .bin is written beside it)")->required();
  exp->callback([&action, world, out] {
    action = [world, out] {
      require_writable_output(*out);
      const World w = load_world(*world);
      const auto model = SimModel::build(&w);
      model->export_xml(*out);
      std::cout << fmt::format("{}: {} geoms, {} bodies; opens with mujoco's mj_loadXML\n", *out,
                               model->model()->ngeom, model->model()->nbody);
    };
  });
}

}  // namespace hipan::cli
