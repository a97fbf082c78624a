#include "hipan/rl/modules.h"

#include <cmath>

namespace hipan {

MlpImpl::MlpImpl(int in, const std::vector<int>& hidden, int out, bool activate_last) : in_dim(in), out_dim(out) {
  layers = torch::nn::Sequential();
  int prev = in;
  for (int h : hidden) {
    layers->push_back(torch::nn::Linear(prev, h));
    layers->push_back(torch::nn::ELU());
    prev = h;
  }
  layers->push_back(torch::nn::Linear(prev, out));
  if (activate_last) layers->push_back(torch::nn::ELU());
  register_module("layers", layers);
}

NormalizerImpl::NormalizerImpl(int dim, double e) : eps(e) {
  mean = register_buffer("mean", torch::zeros({dim}));
  var = register_buffer("var", torch::ones({dim}));
  count = register_buffer("count", torch::zeros({1}, torch::kFloat64));
}

void NormalizerImpl::update(const torch::Tensor& x) {
  torch::NoGradGuard guard;
  const double n = static_cast<double>(x.size(0));
  if (n == 0) return;
  const double c = count.item<double>();
  const double total = c + n;
  const auto batch_mean = x.mean(0);
  const auto batch_var = x.var(0, /*unbiased=*/false);
  const auto delta = batch_mean - mean;
  // parallel variance merge (chan et al.)
  const auto new_mean = mean + delta * (n / total);
  const auto m2 = var * c + batch_var * n + delta.pow(2) * (c * n / total);
  mean.copy_(new_mean);
  var.copy_(m2 / total);
  count.fill_(total);
}

torch::Tensor NormalizerImpl::forward(const torch::Tensor& x) const { return (x - mean) / (var.sqrt() + eps); }

ActorCriticImpl::ActorCriticImpl(int obs_dim, int critic_dim, int action_dim, const ActorCriticConfig& c) {
  actor = register_module("actor", Mlp(obs_dim, c.actor_hidden, action_dim));
  critic = register_module("critic", Mlp(critic_dim, c.critic_hidden, 1));
  log_std = register_parameter("log_std", torch::full({action_dim}, std::log(c.init_std)));
}

torch::Tensor gaussian_log_prob(const torch::Tensor& x, const torch::Tensor& mean, const torch::Tensor& std) {
  const double half_log_2pi = 0.5 * std::log(2 * M_PI);
  return (-(x - mean).pow(2) / (2 * std.pow(2)) - std.log() - half_log_2pi).sum(-1);
}

torch::Tensor gaussian_entropy(const torch::Tensor& std, int64_t batch) {
  const double c = 0.5 + 0.5 * std::log(2 * M_PI);
  return (std.log() + c).sum(-1).expand({batch});
}

void init_linear_layers(torch::nn::Module& module, torch::Generator& gen) {
  torch::NoGradGuard guard;
  for (auto& m : module.modules(/*include_self=*/true)) {
    if (auto* lin = m->as<torch::nn::Linear>()) {
      const double bound = 1.0 / std::sqrt(static_cast<double>(lin->weight.size(1)));
      lin->weight.uniform_(-bound, bound, gen);
      lin->bias.uniform_(-bound, bound, gen);
    }
  }
}

}  // namespace hipan
