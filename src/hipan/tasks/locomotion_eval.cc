#include "hipan/tasks/locomotion_eval.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "hipan/core/config.h"
#include "hipan/core/error.h"
#include "hipan/core/parallel.h"
#include "hipan/core/progress.h"
#include "hipan/world/family.h"

namespace hipan {

LocomotionConfig held_command_env(LocomotionConfig c, const PolicyFile& policy) {
  c.student_history = locomotion_student_history(policy.layout());
  c.gait = GaitPrior::from_json(policy.metadata("gait", "{}"), "policy");
  c.command_curriculum = false;
  c.terrain_curriculum = false;
  c.resample_s = 1e9;
  return c;
}

namespace {

// the nominal command: the curriculum's start (standing still at the trained stance height)
const std::array<double, kNumCommands> kNominal = CurriculumConfig{}.start;


// the sweeps' env: flat ground, held commands
LocomotionConfig eval_env_config(const PolicyFile& policy, const std::string& dr, double episode_s) {
  LocomotionConfig c = held_command_env(LocomotionConfig{}, policy);
  c.flat = true;
  c.dr_preset = dr;
  c.episode_s = episode_s + 1.0;  // our episodes end by themselves, not by the env's clock
  return c;
}

}  // namespace

HoldGains hold_gains(const std::vector<HoldRecord>& holds, int k, double nominal) {
  HoldGains g;
  double mc = 0, ma = 0;
  int m = 0;
  for (const auto& h : holds) {
    if (h.channel == k) mc += h.command[k], ma += h.achieved[k], ++m;
  }
  if (m < 2) return g;
  mc /= m, ma /= m;
  double cov = 0, var = 0;
  std::array<double, 2> ca{}, cc{};  // below, above: sums of dc da and dc^2 about the nominal
  for (const auto& h : holds) {
    if (h.channel != k) continue;
    cov += (h.command[k] - mc) * (h.achieved[k] - ma);
    var += (h.command[k] - mc) * (h.command[k] - mc);
    const double dc = h.command[k] - nominal;
    if (dc == 0) continue;
    const int side = dc > 0 ? 1 : 0;
    ca[side] += dc * (h.achieved[k] - nominal), cc[side] += dc * dc;
  }
  g.overall = var > 0 ? cov / var : 0.0;
  g.below = cc[0] > 0 ? ca[0] / cc[0] : 0.0;
  g.above = cc[1] > 0 ? ca[1] / cc[1] : 0.0;
  return g;
}

// one policy step for every robot: observe, act (in parallel), step
void policy_step(LocomotionEnv& env, const PolicyFile& policy, std::vector<float>& obs, std::vector<float>& act,
                 StepResult& res) {
  const int n = env.num_envs(), d = env.obs_layout().size();
  env.observe(obs.data(), obs.data());
  parallel_for(n, [&](int64_t i) {
    const std::vector<float> o(obs.begin() + i * d, obs.begin() + (i + 1) * d);
    const std::vector<float> a = policy.act(o);
    std::copy(a.begin(), a.end(), act.begin() + i * kNumJoints);
  });
  env.step(act.data(), res);
}

LocoEvalResult evaluate_locomotion(const PolicyFile& policy, const LocoEvalConfig& c) {
  LocomotionEnv env(eval_env_config(policy, c.dr, c.episode_s), c.episodes, c.seed);
  policy.require_layout(env.obs_layout());
  LocoEvalResult out;
  out.episodes = c.episodes;
  out.ranges = policy_command_ranges(policy);
  const double dt = 0.02;
  const int steps = static_cast<int>(std::lround(c.episode_s / dt));
  const int hold = static_cast<int>(std::lround(c.hold_s / dt)), settle = static_cast<int>(std::lround(c.settle_s / dt));
  const int n = c.episodes, d = env.obs_layout().size();
  std::vector<float> obs(static_cast<size_t>(n) * d), act(static_cast<size_t>(n) * kNumJoints);
  std::vector<uint8_t> fell(n, 0);
  std::vector<std::array<double, kNumCommands>> sum(n), cmd(n);
  std::vector<int> count(n, 0);
  std::array<double, kNumCommands> sq{};
  int64_t sq_n = 0, coll = 0, coll_n = 0;
  double power = 0;
  Rng rng(c.seed, 0xe7a1);
  StepResult res;
  // robot i's hold number k varies channel (k + i) mod 5: the channel held at step t
  auto channel_at = [&](int t, int i) { return (t / hold + i) % kNumCommands; };
  auto close_hold = [&](int i, int channel) {
    HoldRecord r;
    r.command = cmd[i];
    r.channel = channel;
    for (int k = 0; k < kNumCommands; ++k) r.achieved[k] = sum[i][k] / count[i];
    out.holds.push_back(r);
  };
  Progress line("eval locomotion", steps, "steps");
  for (int t = 0; t < steps; ++t) {
    if (t % hold == 0) {
      // close the holds, then draw the next
      for (int i = 0; i < n; ++i) {
        if (t > 0 && !fell[i] && count[i] > 0) close_hold(i, channel_at(t - 1, i));
        const int ch = channel_at(t, i);
        cmd[i] = kNominal;
        cmd[i][ch] = rng.uniform(out.ranges[ch][0], out.ranges[ch][1]);
        env.hold_command(i, cmd[i]);
        sum[i].fill(0);
        count[i] = 0;
      }
    }
    policy_step(env, policy, obs, act, res);
    for (int i = 0; i < n; ++i) {
      if (fell[i]) continue;
      if (res.terminated[i]) {
        fell[i] = 1;
        out.falls.push_back({(t + 1) * dt, channel_at(t, i), cmd[i]});
        continue;
      }
      const auto a = env.achieved(i);
      if (t % hold >= settle) {
        for (int k = 0; k < kNumCommands; ++k) {
          sum[i][k] += a[k];
          sq[k] += (a[k] - cmd[i][k]) * (a[k] - cmd[i][k]);
        }
        ++count[i];
        ++sq_n;
      }
      coll += env.sim().collided(i);
      ++coll_n;
      const auto tau = env.sim().torques(i);
      const mjData* md = env.sim().data(i);
      for (int j = 0; j < kNumJoints; ++j) power += std::abs(tau[j] * md->qvel[env.sim().model().index().dof[j]]);
    }
    line.advance(1);
  }
  line.finish();
  for (int i = 0; i < n; ++i) {
    if (!fell[i] && count[i] > 0) close_hold(i, channel_at(steps - 1, i));
  }
  for (int k = 0; k < kNumCommands; ++k) out.rmse[k] = sq_n ? std::sqrt(sq[k] / sq_n) : 0.0;
  for (int k = 0; k < kNumCommands; ++k) {
    const HoldGains g = hold_gains(out.holds, k, kNominal[k]);
    out.gain[k] = g.overall, out.gain_by_side[k] = {g.below, g.above};
  }
  out.fall_rate = static_cast<double>(out.falls.size()) / n;
  out.collision_rate = coll_n ? static_cast<double>(coll) / coll_n : 0.0;
  out.power_w = coll_n ? power / coll_n : 0.0;
  return out;
}

CalibrationConfig CalibrationConfig::from_config(const ConfigReader& c) {
  CalibrationConfig k;
  const ConfigReader st = c.child("step");
  k.rest_s = st.get_positive("rest_s", k.rest_s);
  k.step_s = st.get_positive("step_s", k.step_s);
  k.step_robots = static_cast<int>(st.get_int("robots", k.step_robots));
  k.step_sizes = st.get_doubles("sizes", k.step_sizes);
  k.accel_margin = st.get_positive("accel_margin", k.accel_margin);
  if (k.step_robots < 1) st.fail("robots", "a robot count >= 1");
  for (const double f : k.step_sizes) {
    if (!(f > 0 && f <= 1)) st.fail("sizes", "shares of the reached range in (0, 1]");
  }
  const ConfigReader po = c.child("posture");
  k.heights = po.get_increasing("heights", k.heights);
  k.rolls = po.get_increasing("rolls", k.rolls);
  k.posture_robots = static_cast<int>(po.get_int("robots", k.posture_robots));
  if (k.posture_robots < 1) po.fail("robots", "a robot count >= 1");
  k.hold_s = po.get_positive("hold_s", k.hold_s);
  k.settle_s = po.get_nonnegative("settle_s", k.settle_s);
  if (k.settle_s >= k.hold_s) po.fail("settle_s", "less than hold_s");
  k.stand_share = po.get_nonnegative("stand_share", k.stand_share);
  if (k.stand_share > 1) po.fail("stand_share", "a share in [0, 1]");
  k.vx = po.get_range("vx", k.vx);
  k.wz = po.get_range("wz", k.wz);
  if (c.has("roll_rate")) {
    const ConfigReader rr = c.child("roll_rate");
    k.roll_rates = rr.get_increasing("rates", k.roll_rates, 0.0);
    k.roll_amplitude = rr.get_positive("amplitude", k.roll_amplitude);
    k.roll_rate_robots = static_cast<int>(rr.get_int("robots", k.roll_rate_robots));
    if (k.roll_rate_robots < 2) rr.fail("robots", "a robot count >= 2 (half hold each end at rate 0)");
    k.roll_rate_hold_s = rr.get_positive("hold_s", k.roll_rate_hold_s);
  }
  return k;
}

CalibrationConfig CalibrationConfig::load_default() {
  const ConfigReader c = ConfigReader::load(config_dir() / "calibration.yaml");
  CalibrationConfig k = from_config(c);
  c.check_unknown();
  return k;
}

ResponseModel calibrate_locomotion(const PolicyFile& policy, const LocoEvalConfig& c, CalibrationCurves* curves) {
  const double dt = 0.02, rest_s = c.calibration.rest_s, step_s = c.calibration.step_s;
  const int robots = c.calibration.step_robots;
  const auto ranges = policy_command_ranges(policy);
  ResponseModel m = ResponseModel::provisional();
  m.source = "measured: " + policy.metadata("task", "policy") + " (" + c.dr + " preset, flat ground)";
  CalibrationCurves local;
  CalibrationCurves& cv = curves != nullptr ? *curves : local;
  cv.dt = dt;
  for (int ch = 0; ch < kNumCommands; ++ch) {
    m.channels[ch].range = ranges[ch];
    // sizes: a third, two thirds and all of the reached range on each side of the nominal value
    std::vector<double> targets;
    for (double f : c.calibration.step_sizes) {
      for (int side : {-1, 1}) {
        const double edge = side > 0 ? ranges[ch][1] : ranges[ch][0];
        const double v = kNominal[ch] + f * (edge - kNominal[ch]);
        if (std::abs(v - kNominal[ch]) > 1e-3) targets.push_back(v);
      }
    }
    std::map<double, std::vector<ResponsePoint>> by_size;
    double accel = 0;
    for (double v : targets) {
      LocomotionEnv env(eval_env_config(policy, c.dr, rest_s + step_s), robots, c.seed + ch * 101 + static_cast<uint64_t>(by_size.size()));
      policy.require_layout(env.obs_layout());
      const int d = env.obs_layout().size();
      std::vector<float> obs(static_cast<size_t>(robots) * d), act(static_cast<size_t>(robots) * kNumJoints);
      StepResult res;
      auto command = kNominal;
      for (int i = 0; i < robots; ++i) env.hold_command(i, command);
      const int rest = static_cast<int>(rest_s / dt), total = static_cast<int>((rest_s + step_s) / dt);
      std::vector<double> mean(total - rest, 0.0);
      std::vector<std::vector<double>> per(robots, std::vector<double>(total - rest, 0.0));
      std::vector<uint8_t> fell(robots, 0);
      std::vector<double> y0(robots, 0);
      for (int t = 0; t < total; ++t) {
        if (t == rest) {
          command[ch] = v;
          for (int i = 0; i < robots; ++i) env.hold_command(i, command), y0[i] = env.achieved(i)[ch];
        }
        policy_step(env, policy, obs, act, res);
        for (int i = 0; i < robots; ++i) {
          fell[i] |= res.terminated[i];
          if (t >= rest) per[i][t - rest] = env.achieved(i)[ch];
        }
      }
      int ok = 0;
      for (int i = 0; i < robots; ++i) {
        if (fell[i]) continue;
        ++ok;
        for (size_t k = 0; k < mean.size(); ++k) mean[k] += per[i][k];
      }
      if (ok == 0) continue;
      for (double& x : mean) x /= ok;
      cv.responses[ch].push_back({v, mean});
      // the fit: y = y0 + (ss - y0) (1 - exp(-(t - delay) / tau)) from the 10 % and 63 % crossings
      double start = 0;
      for (int i = 0; i < robots; ++i) start += fell[i] ? 0 : y0[i];
      start /= ok;
      const size_t tail = mean.size() / 2;
      double ss = 0, var = 0;
      for (size_t k = tail; k < mean.size(); ++k) ss += mean[k];
      ss /= (mean.size() - tail);
      for (int i = 0; i < robots; ++i) {
        if (fell[i]) continue;
        for (size_t k = tail; k < mean.size(); ++k) var += (per[i][k] - ss) * (per[i][k] - ss);
      }
      var /= ok * (mean.size() - tail);
      const double span = ss - start;
      double t10 = -1, t63 = -1;
      for (size_t k = 0; k < mean.size(); ++k) {
        const double f = std::abs(span) > 1e-6 ? (mean[k] - start) / span : 1.0;
        if (t10 < 0 && f >= 0.1) t10 = (k + 1) * dt;
        if (t63 < 0 && f >= 0.632) t63 = (k + 1) * dt;
        if (k > 0) accel = std::max(accel, std::abs(mean[k] - mean[k - 1]) / dt);
      }
      if (t10 < 0) t10 = dt;
      if (t63 < 0) t63 = step_s;
      ResponsePoint p;
      p.command = std::abs(v);
      p.tau = std::max(dt, (t63 - t10) / (1.0 - 0.1054));
      p.delay = std::max(0.0, t10 - 0.1054 * p.tau);
      if (std::abs(span) < 0.2 * std::abs(v - start)) {
        // the channel barely answers: no crossing times to trust; a slow lag, no delay
        p.tau = step_s;
        p.delay = 0;
      }
      p.gain = std::abs(v) > 1e-6 ? ss / v : 1.0;
      p.noise = std::sqrt(std::max(0.0, var));
      by_size[std::round(std::abs(v) * 1000) / 1000].push_back(p);
    }
    // one point per size (the two signs averaged), by increasing size
    std::vector<ResponsePoint> points;
    for (const auto& [size, ps] : by_size) {
      ResponsePoint a{size, 0, 0, 0, 0};
      for (const auto& p : ps) a.delay += p.delay, a.tau += p.tau, a.gain += p.gain, a.noise += p.noise;
      a.delay /= ps.size(), a.tau /= ps.size(), a.gain /= ps.size(), a.noise /= ps.size();
      points.push_back(a);
    }
    if (!points.empty()) m.channels[ch].points = points;
    if (accel > 0) m.channels[ch].accel = c.calibration.accel_margin * accel;  // the steepest slope, with room
  }
  return m;
}

PostureTable calibrate_posture(const PolicyFile& policy, const LocoEvalConfig& c) {
  const CalibrationConfig& k = c.calibration;
  const double dt = 0.02, settle_s = k.settle_s, hold_s = k.hold_s;
  const int robots = k.posture_robots;
  PostureTable t;
  t.heights = k.heights;
  t.rolls = k.rolls;
  const int cells = static_cast<int>(t.heights.size() * t.rolls.size()), n = cells * robots;
  LocomotionEnv env(eval_env_config(policy, "none", hold_s), n, c.seed + 7);
  policy.require_layout(env.obs_layout());
  Rng rng(c.seed, 0x905e);
  for (int i = 0; i < n; ++i) {
    const int cell = i / robots;
    const bool stand = rng.uniform() < k.stand_share;
    const double vx = stand ? 0.0 : rng.uniform(k.vx[0], k.vx[1]), wz = stand ? 0.0 : rng.uniform(k.wz[0], k.wz[1]);
    env.hold_command(i, std::array<double, kNumCommands>{vx, 0.0, wz, t.heights[cell / t.rolls.size()],
                                                        t.rolls[cell % t.rolls.size()]});
  }
  const int d = env.obs_layout().size(), steps = static_cast<int>(std::lround(hold_s / dt));
  const int settle = static_cast<int>(std::lround(settle_s / dt));
  std::vector<float> obs(static_cast<size_t>(n) * d), act(static_cast<size_t>(n) * kNumJoints);
  std::vector<int> since(n, 0);  // steps since the robot's (re)start
  std::vector<double> dev(cells, 0), h(cells, 0), roll(cells, 0), falls(cells, 0), count(cells, 0);
  const auto& spec = RobotSpec::go1();
  const auto& ix = env.sim().model().index();
  StepResult res;
  Progress line("calibrate posture", steps, "steps");
  for (int s = 0; s < steps; ++s) {
    policy_step(env, policy, obs, act, res);
    for (int i = 0; i < n; ++i) {
      const int cell = i / robots;
      if (res.terminated[i]) {
        falls[cell] += 1, since[i] = 0;  // reset by the env: it steps to the posture again
        continue;
      }
      if (++since[i] < settle) continue;
      const mjData* md = env.sim().data(i);
      double q2 = 0;
      for (int j = 0; j < kNumJoints; ++j) q2 += (md->qpos[ix.qpos[j]] - spec.q0[j]) * (md->qpos[ix.qpos[j]] - spec.q0[j]);
      const auto a = env.achieved(i);
      dev[cell] += q2, h[cell] += a[kCmdHeight], roll[cell] += a[kCmdRoll], count[cell] += 1;
    }
    line.advance(1);
  }
  line.finish();
  t.height_reach = {1e9, -1e9}, t.roll_reach = {1e9, -1e9};
  for (int k = 0; k < cells; ++k) {
    t.fall_rate.push_back(falls[k] / (robots * hold_s));
    t.joint_deviation.push_back(count[k] > 0 ? dev[k] / count[k] : 0.0);
    if (count[k] == 0) continue;
    t.height_reach = {std::min(t.height_reach[0], h[k] / count[k]), std::max(t.height_reach[1], h[k] / count[k])};
    t.roll_reach = {std::min(t.roll_reach[0], roll[k] / count[k]), std::max(t.roll_reach[1], roll[k] / count[k])};
  }
  return t;
}

RollRateHazard calibrate_roll_rate(const PolicyFile& policy, const LocoEvalConfig& c) {
  const CalibrationConfig& k = c.calibration;
  const double dt = 0.02, hold_s = k.roll_rate_hold_s, a = k.roll_amplitude;
  const int robots = k.roll_rate_robots, cells = static_cast<int>(k.roll_rates.size()), n = cells * robots;
  LocomotionEnv env(eval_env_config(policy, "none", hold_s), n, c.seed + 11);
  policy.require_layout(env.obs_layout());
  Rng rng(c.seed, 0x7011);
  // per robot: its walk, and where on the triangle wave between -a and +a its roll command starts
  std::vector<std::array<double, kNumCommands>> cmd(n);
  std::vector<double> phase(n);
  for (int i = 0; i < n; ++i) {
    const bool stand = rng.uniform() < k.stand_share;
    const double vx = stand ? 0.0 : rng.uniform(k.vx[0], k.vx[1]), wz = stand ? 0.0 : rng.uniform(k.wz[0], k.wz[1]);
    cmd[i] = {vx, 0.0, wz, kNominal[kCmdHeight], 0.0};
    phase[i] = rng.uniform(0.0, 4 * a);  // the wave's period is 4a / rate: phase in roll-travel units
  }
  auto roll_at = [&](int i, double t) {
    const double rate = k.roll_rates[i / robots];
    if (rate == 0) return (i % robots) % 2 == 0 ? a : -a;  // held at one end
    const double u = std::fmod(phase[i] + rate * t, 4 * a);  // travel along -a -> +a -> -a
    return u < 2 * a ? -a + u : 3 * a - u;
  };
  const int d = env.obs_layout().size(), steps = static_cast<int>(std::lround(hold_s / dt));
  std::vector<float> obs(static_cast<size_t>(n) * d), act(static_cast<size_t>(n) * kNumJoints);
  std::vector<double> falls(cells, 0);
  StepResult res;
  Progress line("calibrate roll rate", steps, "steps");
  for (int s = 0; s < steps; ++s) {
    for (int i = 0; i < n; ++i) {
      cmd[i][kCmdRoll] = roll_at(i, s * dt);
      env.hold_command(i, cmd[i]);
    }
    policy_step(env, policy, obs, act, res);
    for (int i = 0; i < n; ++i) falls[i / robots] += res.terminated[i] ? 1 : 0;  // the env resets it
    line.advance(1);
  }
  line.finish();
  RollRateHazard h;
  h.rates = k.roll_rates;
  h.amplitude = a;
  for (int j = 0; j < cells; ++j) h.fall_rate.push_back(falls[j] / (robots * hold_s));
  return h;
}

std::vector<std::array<double, 11>> play_locomotion(const PolicyFile& policy, const std::array<double, kNumCommands>& command,
                                                    double seconds, const std::string& dr, uint64_t seed) {
  LocomotionEnv env(eval_env_config(policy, dr, seconds), 1, seed);
  policy.require_layout(env.obs_layout());
  env.hold_command(0, command);
  const int d = env.obs_layout().size();
  std::vector<float> obs(d), act(kNumJoints);
  StepResult res;
  std::vector<std::array<double, 11>> rows;
  const int steps = static_cast<int>(std::lround(seconds / 0.02));
  for (int t = 0; t < steps; ++t) {
    policy_step(env, policy, obs, act, res);
    if (res.terminated[0]) break;  // a fall ends the trajectory
    const Vec3 p = env.sim().base_position(0), e = env.sim().euler(0);
    const auto a = env.achieved(0);
    rows.push_back({(t + 1) * 0.02, p.x(), p.y(), p.z(), e.x(), e.y(), e.z(), a[kCmdHeight], a[kCmdVx], a[kCmdVy], a[kCmdWz]});
  }
  return rows;
}

}  // namespace hipan

namespace hipan {

double MarginRow::margin() const {
  const double in = standing.at("total");
  return in > 0 ? walking.at("total") / in - 1.0 : 0.0;
}

std::vector<MarginRow> reward_margins(const PolicyFile& policy, const LocomotionConfig& training_env,
                                      const MarginConfig& mc) {
  const double h0 = CurriculumConfig{}.start[kCmdHeight];
  // one run of every robot holding `command`: each term's mean per robot step, and the clipped total
  auto run = [&](bool terrain, double vx, double wz, double* dt, double h = -1.0, double* held_h = nullptr) {
    if (h < 0) h = h0;
    LocomotionConfig c = held_command_env(training_env, policy);
    c.flat = !terrain;
    c.random_initial_age = false;
    c.max_init_level = mc.max_level;
    c.rewards.penalty_start = 1.0;  // the penalties at full weight, where the penalty curriculum ends
    LocomotionEnv env(c, mc.robots, mc.seed);
    policy.require_layout(env.obs_layout());
    for (int i = 0; i < mc.robots; ++i) env.hold_command(i, std::array<double, kNumCommands>{vx, 0.0, wz, h, 0.0});
    std::vector<float> obs, act;
    obs.resize(static_cast<size_t>(mc.robots) * env.obs_layout().size()), act.resize(static_cast<size_t>(mc.robots) * kNumJoints);
    StepResult res;
    std::map<std::string, double> sum;
    *dt = env.dt();
    const int steps = std::max(1, static_cast<int>(std::lround(mc.seconds / env.dt())));
    for (int s = 0; s < steps; ++s) {
      policy_step(env, policy, obs, act, res);
      for (float r : res.rewards) sum["total"] += r / mc.robots;
      for (const auto& [k, v] : res.extras) {
        if (k.rfind("reward/", 0) == 0) sum[k.substr(7)] += v;
      }
      if (held_h && 2 * s >= steps) {  // the stance height held over the run's second half
        for (int i = 0; i < mc.robots; ++i) *held_h += env.achieved(i)[kCmdHeight] / mc.robots;
      }
    }
    if (held_h) *held_h /= steps - (steps + 1) / 2;
    for (auto& [k, v] : sum) v /= steps;
    return sum;
  };
  const LocoRewardConfig& rc = training_env.rewards;
  std::vector<MarginRow> rows;
  for (bool terrain : {false, true}) {
    double dt = 0;
    // standing still (the command zero for the policy and its gait prior alike), the same for every
    // held speed but r1's, which is what standing earns against that speed
    const std::map<std::string, double> standing = run(terrain, 0.0, 0.0, &dt);
    // what standing earns in term `key` against the held command, in place of its own run's
    auto held_against = [&](MarginRow& row, const char* key, double earned) {
      earned *= rc.scale_by_dt ? dt : 1.0;
      row.standing["total"] += earned - row.standing[key];
      row.standing[key] = earned;
    };
    for (double vx : mc.commands) {
      MarginRow row;
      row.terrain = terrain;
      row.command = vx;
      row.walking = run(terrain, vx, 0.0, &dt);
      row.standing = standing;
      held_against(row, "r1_velocity",
                   rc.weights[0] * reward_velocity_tracking(vx, 0.0, 0.0, 0.0, rc.sigma[0], rc.squared_tracking_kernels));
      rows.push_back(std::move(row));
    }
    for (double wz : mc.turns) {
      MarginRow row;
      row.terrain = terrain;
      row.turn = wz;
      row.walking = run(terrain, 0.0, wz, &dt);
      row.standing = standing;
      held_against(row, "r2_yaw_rate", rc.weights[1] * reward_yaw_rate_tracking(wz, 0.0, rc.sigma[1], rc.squared_tracking_kernels));
      rows.push_back(std::move(row));
    }
    if (!mc.heights.empty()) {
      // walking tall at the height rows' speed: the same run for every held height but r3's, which is
      // what the tall walk (its mean height over the run's second half) earns against that height
      double tall_h = 0;
      const std::map<std::string, double> tall = run(terrain, mc.height_speed, 0.0, &dt, h0, &tall_h);
      for (double h : mc.heights) {
        MarginRow row;
        row.terrain = terrain;
        row.command = mc.height_speed;
        row.height = h;
        row.walking = run(terrain, mc.height_speed, 0.0, &dt, h, &row.achieved_height);
        row.standing = tall;
        held_against(row, "r3_height", rc.weights[2] * reward_height_tracking(h, tall_h, rc.sigma[2], rc.squared_posture_kernels));
        rows.push_back(std::move(row));
      }
    }
  }
  return rows;
}

}  // namespace hipan
