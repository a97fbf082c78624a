#include "hipan/rl/ppo.h"

#include <algorithm>

namespace hipan {

PpoConfig PpoConfig::from_config(const ConfigReader& c) {
  PpoConfig p;
  p.steps_per_env = static_cast<int>(c.get_int("steps_per_env", p.steps_per_env));
  p.epochs = static_cast<int>(c.get_int("epochs", p.epochs));
  p.minibatches = static_cast<int>(c.get_int("minibatches", p.minibatches));
  if (p.steps_per_env < 1 || p.epochs < 1 || p.minibatches < 1) c.fail("steps_per_env", "positive counts");
  p.clip = c.get_positive("clip", p.clip);
  p.clipped_value_loss = c.get_bool("clipped_value_loss", p.clipped_value_loss);
  p.value_coef = c.get_nonnegative("value_coef", p.value_coef);
  p.gamma = c.get_positive("gamma", p.gamma);
  p.lambda = c.get_nonnegative("lambda", p.lambda);
  p.entropy_coef = c.get_nonnegative("entropy_coef", p.entropy_coef);
  p.learning_rate = c.get_positive("learning_rate", p.learning_rate);
  const std::string schedule = c.get_string("schedule", "adaptive");
  if (schedule != "adaptive" && schedule != "fixed" && schedule != "linear") {
    c.fail("schedule", "adaptive (rsl_rl's kl target), fixed or linear (annealed to 0 over the run's iterations)");
  }
  p.adaptive_lr = schedule == "adaptive";
  p.linear_lr = schedule == "linear";
  p.desired_kl = c.get_positive("desired_kl", p.desired_kl);
  p.max_grad_norm = c.get_positive("max_grad_norm", p.max_grad_norm);
  p.normalize_obs = c.get_bool("normalize_obs", p.normalize_obs);
  p.unnormalized_slices = c.get_strings("unnormalized_slices", p.unnormalized_slices);
  if (c.has("symmetry")) {
    const ConfigReader y = c.child("symmetry");
    p.symmetry_augmentation = y.get_bool("augmentation", p.symmetry_augmentation);
    p.mirror_loss_coef = y.get_nonnegative("mirror_loss", p.mirror_loss_coef);
    const std::string old_logp = y.get_string("old_log_prob", "original");
    if (old_logp != "original" && old_logp != "mirrored") y.fail("old_log_prob", "original (rsl_rl's) or mirrored");
    p.mirrored_old_log_prob = old_logp == "mirrored";
  }
  p.init_policy = c.get_string("init_policy", p.init_policy);
  p.resume_widening = c.get_strings("resume_widening", p.resume_widening);
  p.critic_warmup = static_cast<int>(c.get_int("critic_warmup", p.critic_warmup));
  if (p.critic_warmup < 0) c.fail("critic_warmup", "a number of iterations >= 0");
  if (p.critic_warmup > 0 && p.init_policy.empty()) c.fail("critic_warmup", "0 unless init_policy names a policy");
  p.update_threads = static_cast<int>(c.get_int("update_threads", p.update_threads));
  if (p.update_threads < 0) c.fail("update_threads", "a thread count >= 0 (0: the run's torch_threads)");
  const ConfigReader n = c.child("network");
  auto ints = [&](const std::string& key, const std::vector<int>& fallback) { return layer_sizes(n, key, fallback); };
  p.network.actor_hidden = ints("actor_hidden", p.network.actor_hidden);
  p.network.critic_hidden = ints("critic_hidden", p.network.critic_hidden);
  p.network.init_std = n.get_positive("init_std", p.network.init_std);
  p.network.max_std = n.get_nonnegative("max_std", p.network.max_std);
  if (p.network.max_std > 0 && p.network.max_std < p.network.init_std) n.fail("max_std", "0 (none) or at least init_std");
  p.network.encoder_slices = n.get_strings("encoder_slices", p.network.encoder_slices);
  p.network.encoder_hidden = ints("encoder_hidden", p.network.encoder_hidden);
  p.network.latent = static_cast<int>(n.get_int("latent", p.network.latent));
  if (p.network.latent < 1) n.fail("latent", "a positive latent size");
  if (n.has("spatial")) p.network.spatial = spatial_encoder_config(n.child("spatial"));
  if (p.network.spatial.enabled()) {
    if (!p.network.encoder_slices.empty()) n.fail("encoder_slices", "no encoder_slices beside a spatial encoder");
    p.network.encoder_slices = {p.network.spatial.slice3d, p.network.spatial.slice2d};
    for (const std::string& e : p.network.spatial.extra2d) p.network.encoder_slices.push_back(e);
  }
  return p;
}

ConvEncoderConfig conv_encoder_config(const ConfigReader& c, ConvEncoderConfig e) {
  e.channels = layer_sizes(c, "channels", e.channels);
  e.kernels = layer_sizes(c, "kernels", e.kernels);
  e.strides = layer_sizes(c, "strides", e.strides);
  e.latent = static_cast<int>(c.get_int("features", e.latent));
  if (e.kernels.size() != e.channels.size() || e.strides.size() != e.channels.size()) {
    c.fail("channels", "channels, kernels and strides of one length (one entry per conv layer)");
  }
  if (e.latent < 1) c.fail("features", "a positive feature size");
  return e;
}

SpatialEncoderConfig spatial_encoder_config(const ConfigReader& c) {
  SpatialEncoderConfig s;
  const std::vector<std::string> slices = c.get_strings("slices", {});
  if (slices.size() < 2) {
    c.fail("slices", "the map slice names, [M_3D's, M_2.5D's, further M_2.5D channels], e.g. [map3d, map25d] or "
                     "[map3d, map25d, visits25d]");
  }
  s.slice3d = slices[0], s.slice2d = slices[1];
  s.extra2d.assign(slices.begin() + 2, slices.end());
  const std::vector<int> a = layer_sizes(c, "shape3d", {s.shape3d.begin(), s.shape3d.end()});
  const std::vector<int> b = layer_sizes(c, "shape2d", {s.shape2d.begin(), s.shape2d.end()});
  if (a.size() != 3) c.fail("shape3d", "three sizes (x, y, z)");
  if (b.size() != 2) c.fail("shape2d", "two sizes (x, y)");
  std::copy(a.begin(), a.end(), s.shape3d.begin());
  std::copy(b.begin(), b.end(), s.shape2d.begin());
  if (c.has("map3d")) s.map3d = conv_encoder_config(c.child("map3d"), s.map3d);
  if (c.has("map25d")) s.map25d = conv_encoder_config(c.child("map25d"), s.map25d);
  s.latent = static_cast<int>(c.get_int("latent", s.latent));
  if (s.latent < 1) c.fail("latent", "a positive latent size");
  return s;
}

std::vector<int> layer_sizes(const ConfigReader& c, const std::string& key, const std::vector<int>& fallback) {
  std::vector<int> out;
  for (double v : c.get_doubles(key, std::vector<double>(fallback.begin(), fallback.end()))) {
    if (v < 1 || v != static_cast<int>(v)) c.fail(key, "a list of positive layer sizes");
    out.push_back(static_cast<int>(v));
  }
  return out;
}

torch::Tensor surrogate_loss(const torch::Tensor& ratio, const torch::Tensor& adv, double clip) {
  const auto a = -adv * ratio;
  const auto b = -adv * torch::clamp(ratio, 1.0 - clip, 1.0 + clip);
  return torch::max(a, b).mean();
}

torch::Tensor value_loss(const torch::Tensor& v, const torch::Tensor& v_old, const torch::Tensor& ret, double clip,
                         bool clipped) {
  if (!clipped) return (ret - v).pow(2).mean();
  const auto v_clipped = v_old + torch::clamp(v - v_old, -clip, clip);
  return torch::max((v - ret).pow(2), (v_clipped - ret).pow(2)).mean();
}

torch::Tensor gaussian_kl(const torch::Tensor& m0, const torch::Tensor& s0, const torch::Tensor& m1,
                          const torch::Tensor& s1) {
  return (torch::log(s1 / s0) + (s0.pow(2) + (m0 - m1).pow(2)) / (2.0 * s1.pow(2)) - 0.5).sum(-1).mean();
}

double adapt_learning_rate(double lr, double kl, double desired_kl) {
  if (kl > 2.0 * desired_kl) lr = std::max(1e-5, lr / 1.5);
  else if (kl < 0.5 * desired_kl && kl > 0.0) lr = std::min(1e-2, lr * 1.5);
  return lr;
}

}  // namespace hipan
