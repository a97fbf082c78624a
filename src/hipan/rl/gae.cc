#include "hipan/rl/gae.h"

namespace hipan {

torch::Tensor compute_gae(const torch::Tensor& rewards, const torch::Tensor& values, const torch::Tensor& dones,
                          const torch::Tensor& last_values, double gamma, double lambda) {
  const int64_t T = rewards.size(0);
  auto adv = torch::zeros_like(rewards);
  auto next_adv = torch::zeros_like(last_values);
  auto next_value = last_values;
  for (int64_t t = T - 1; t >= 0; --t) {
    const auto not_done = 1.0 - dones[t];
    const auto delta = rewards[t] + gamma * next_value * not_done - values[t];
    next_adv = delta + gamma * lambda * not_done * next_adv;
    adv[t] = next_adv;
    next_value = values[t];
  }
  return adv;
}

torch::Tensor bootstrap_truncated(const torch::Tensor& rewards, const torch::Tensor& truncated,
                                  const torch::Tensor& final_values, double gamma) {
  return rewards + gamma * final_values * truncated;
}

}  // namespace hipan
