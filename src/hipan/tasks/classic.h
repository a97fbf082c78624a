// two small continuous-control tasks that show the rl core against known
// results: cart-pole with a continuous force, and gymnasium's Pendulum-v1.
#pragma once

#include <memory>

#include "hipan/core/rng.h"
#include "hipan/rl/vec_env.h"

namespace hipan {

struct ClassicConfig {
  int num_envs{16};
  uint64_t seed{0};
  // partial observability for distillation tests: hide the velocities
  bool hide_velocities{false};
};

/// Cart-pole (Barto et al. 1983; gymnasium CartPole-v1 dynamics): a continuous force of at
/// most 10 N, +1 per step, 500-step episodes, failure past 2.4 m or 12 degrees.
std::unique_ptr<VecEnv> make_cartpole(const ClassicConfig& config);

/// Pendulum-v1 (gymnasium): torque at most 2, dt 0.05, 200-step episodes,
/// reward -(theta^2 + 0.1 thetadot^2 + 0.001 u^2).
std::unique_ptr<VecEnv> make_pendulum(const ClassicConfig& config);

}  // namespace hipan
