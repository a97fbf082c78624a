#include "hipan/tasks/classic.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "hipan/core/error.h"

namespace hipan {

namespace {

// a batch of small envs with a fixed-size state, seeded per env
template <int kState>
class ClassicEnv : public VecEnv {
 public:
  ClassicEnv(const ClassicConfig& c, ObsLayout actor, ObsLayout critic, int max_steps)
      : config_(c), actor_(std::move(actor)), critic_(std::move(critic)), max_steps_(max_steps) {
    require(c.num_envs > 0, "classic env", "num_envs must be positive");
    state_.resize(c.num_envs);
    steps_.assign(c.num_envs, 0);
    for (int i = 0; i < c.num_envs; ++i) rng_.emplace_back(c.seed, 100 + i);
  }
  int num_envs() const override { return config_.num_envs; }
  int action_dim() const override { return 1; }
  const ObsLayout& obs_layout() const override { return actor_; }
  const ObsLayout& critic_layout() const override { return critic_; }
  void reset(const std::vector<int>& ids) override {
    for (int i : ids) {
      init(state_[i], rng_[i]);
      steps_[i] = 0;
    }
  }
  void observe(float* obs, float* critic) const override {
    const int a = actor_.size(), c = critic_.size();
    for (int i = 0; i < num_envs(); ++i) {
      write_obs(state_[i], critic + i * c, true);
      write_obs(state_[i], obs + i * a, !config_.hide_velocities);
    }
  }
  void step(const float* actions, StepResult& out) override {
    const int n = num_envs(), c = critic_.size();
    out.rewards.assign(n, 0);
    out.terminated.assign(n, 0);
    out.truncated.assign(n, 0);
    out.final_critic_obs.assign(static_cast<size_t>(n) * c, 0);
    for (int i = 0; i < n; ++i) {
      bool failed = false;
      out.rewards[i] = static_cast<float>(advance(state_[i], actions[i], &failed));
      ++steps_[i];
      if (failed) {
        out.terminated[i] = 1;
      } else if (steps_[i] >= max_steps_) {
        out.truncated[i] = 1;
        write_obs(state_[i], out.final_critic_obs.data() + i * c, true);
      }
      if (out.terminated[i] || out.truncated[i]) reset({i});
    }
  }
  std::string save_state() const override {
    std::string s;
    auto put = [&](const void* p, size_t n) { s.append(static_cast<const char*>(p), n); };
    for (int i = 0; i < num_envs(); ++i) {
      put(state_[i].data(), sizeof(double) * kState);
      put(&steps_[i], sizeof(int));
      put(&rng_[i], sizeof(Rng));
    }
    return s;
  }
  void load_state(const std::string& s) override {
    const size_t each = sizeof(double) * kState + sizeof(int) + sizeof(Rng);
    if (s.size() != each * num_envs()) throw Error("classic env: the saved state has the wrong size");
    const char* p = s.data();
    for (int i = 0; i < num_envs(); ++i) {
      std::memcpy(state_[i].data(), p, sizeof(double) * kState), p += sizeof(double) * kState;
      std::memcpy(&steps_[i], p, sizeof(int)), p += sizeof(int);
      std::memcpy(&rng_[i], p, sizeof(Rng)), p += sizeof(Rng);
    }
  }

 protected:
  using State = std::array<double, kState>;
  virtual void init(State& s, Rng& rng) const = 0;
  virtual double advance(State& s, float action, bool* failed) const = 0;
  virtual void write_obs(const State& s, float* out, bool with_velocities) const = 0;

 private:
  ClassicConfig config_;
  ObsLayout actor_, critic_;
  int max_steps_;
  std::vector<State> state_;
  std::vector<int> steps_;
  std::vector<Rng> rng_;
};

class CartPole : public ClassicEnv<4> {
 public:
  explicit CartPole(const ClassicConfig& c)
      : ClassicEnv<4>(c, layout(c.hide_velocities), layout(false), 500) {
    reset_all();
  }

 private:
  static ObsLayout layout(bool hide) {
    if (hide) return ObsLayout::sequential("cartpole_partial", {{"x", 1}, {"theta", 1}});
    return ObsLayout::sequential("cartpole", {{"x", 1}, {"x_dot", 1}, {"theta", 1}, {"theta_dot", 1}});
  }
  void reset_all() {
    std::vector<int> ids(num_envs());
    for (int i = 0; i < num_envs(); ++i) ids[i] = i;
    reset(ids);
  }
  void init(State& s, Rng& rng) const override {
    for (double& v : s) v = rng.uniform(-0.05, 0.05);
  }
  double advance(State& s, float action, bool* failed) const override {
    // gymnasium CartPole-v1, euler integration, with force = 10 N * clip(action, -1, 1)
    constexpr double g = 9.8, mc = 1.0, mp = 0.1, l = 0.5, tau = 0.02;
    const double force = 10.0 * std::clamp(static_cast<double>(action), -1.0, 1.0);
    const double x = s[0], xd = s[1], th = s[2], thd = s[3];
    const double ct = std::cos(th), st = std::sin(th);
    const double temp = (force + mp * l * thd * thd * st) / (mc + mp);
    const double thacc = (g * st - ct * temp) / (l * (4.0 / 3.0 - mp * ct * ct / (mc + mp)));
    const double xacc = temp - mp * l * thacc * ct / (mc + mp);
    s = {x + tau * xd, xd + tau * xacc, th + tau * thd, thd + tau * thacc};
    *failed = std::abs(s[0]) > 2.4 || std::abs(s[2]) > 12.0 * 3.14159265358979 / 180.0;
    return 1.0;
  }
  void write_obs(const State& s, float* out, bool v) const override {
    if (v) {
      for (int k = 0; k < 4; ++k) out[k] = static_cast<float>(s[k]);
    } else {
      out[0] = static_cast<float>(s[0]);
      out[1] = static_cast<float>(s[2]);
    }
  }
};

class Pendulum : public ClassicEnv<2> {
 public:
  explicit Pendulum(const ClassicConfig& c) : ClassicEnv<2>(c, layout(c.hide_velocities), layout(false), 200) {
    std::vector<int> ids(num_envs());
    for (int i = 0; i < num_envs(); ++i) ids[i] = i;
    reset(ids);
  }

 private:
  static ObsLayout layout(bool hide) {
    if (hide) return ObsLayout::sequential("pendulum_partial", {{"cos_sin", 2}});
    return ObsLayout::sequential("pendulum", {{"cos_sin", 2}, {"theta_dot", 1}});
  }
  void init(State& s, Rng& rng) const override {
    s[0] = rng.uniform(-3.14159265358979, 3.14159265358979);
    s[1] = rng.uniform(-1.0, 1.0);
  }
  double advance(State& s, float action, bool* failed) const override {
    // gymnasium Pendulum-v1; the policy's action is scaled by the max torque 2
    constexpr double g = 10.0, m = 1.0, l = 1.0, dt = 0.05, max_speed = 8.0;
    const double u = std::clamp(2.0 * static_cast<double>(action), -2.0, 2.0);
    const double th = s[0], thd = s[1];
    const double norm = std::remainder(th, 2 * 3.14159265358979);
    const double cost = norm * norm + 0.1 * thd * thd + 0.001 * u * u;
    double nthd = thd + (3 * g / (2 * l) * std::sin(th) + 3.0 / (m * l * l) * u) * dt;
    nthd = std::clamp(nthd, -max_speed, max_speed);
    s = {th + nthd * dt, nthd};
    *failed = false;
    return -cost;
  }
  void write_obs(const State& s, float* out, bool v) const override {
    out[0] = static_cast<float>(std::cos(s[0]));
    out[1] = static_cast<float>(std::sin(s[0]));
    if (v) out[2] = static_cast<float>(s[1]);
  }
};

}  // namespace

std::unique_ptr<VecEnv> make_cartpole(const ClassicConfig& c) { return std::make_unique<CartPole>(c); }
std::unique_ptr<VecEnv> make_pendulum(const ClassicConfig& c) { return std::make_unique<Pendulum>(c); }

}  // namespace hipan
