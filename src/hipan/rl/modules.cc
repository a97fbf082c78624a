#include "hipan/rl/modules.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <cstring>

#include "hipan/core/error.h"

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

void NormalizerImpl::keep_identity(const torch::Tensor& dims) {
  torch::NoGradGuard guard;
  if (dims.numel() == 0) {
    normalized = torch::Tensor();
    return;
  }
  auto keep = torch::ones({mean.size(0)}, torch::kBool);
  keep.index_fill_(0, dims, false);
  normalized = keep.nonzero().flatten();
  mean.index_fill_(0, dims, 0.0);
  var.index_fill_(0, dims, 1.0);
}

void NormalizerImpl::update(const torch::Tensor& input) {
  torch::NoGradGuard guard;
  const double n = static_cast<double>(input.size(0));
  if (n == 0) return;
  const auto x = normalized.defined() ? input.index_select(1, normalized) : input;
  fold(n, x.mean(0), x.var(0, /*unbiased=*/false));
}

void NormalizerImpl::fold(double n, const torch::Tensor& batch_mean, const torch::Tensor& batch_var) {
  torch::NoGradGuard guard;
  if (n == 0) return;
  const bool part = normalized.defined();
  const auto m = part ? mean.index_select(0, normalized) : mean;
  const auto v = part ? var.index_select(0, normalized) : var;
  const double c = count.item<double>();
  const double total = c + n;
  const auto delta = batch_mean - m;
  // parallel variance merge (chan et al.)
  const auto new_mean = m + delta * (n / total);
  const auto m2 = v * c + batch_var * n + delta.pow(2) * (c * n / total);
  if (part) {
    mean.index_copy_(0, normalized, new_mean);
    var.index_copy_(0, normalized, m2 / total);
  } else {
    mean.copy_(new_mean);
    var.copy_(m2 / total);
  }
  count.fill_(total);
}

torch::Tensor NormalizerImpl::forward(const torch::Tensor& x) const {
  const auto scale = var.sqrt() + eps;
  if (!normalized.defined()) return (x - mean) / scale;
  // the identity dims: (x - 0) / (1 + eps) is x / (1 + eps), bit for bit
  auto y = x / scale;
  const auto s = scale.index_select(0, normalized);
  return y.index_copy_(1, normalized, (x.index_select(1, normalized) - mean.index_select(0, normalized)) / s);
}

ActorCriticImpl::ActorCriticImpl(int obs_dim, int critic_dim, int action_dim, const ActorCriticConfig& c,
                                 EncodedSpan span)
    : encoded(span) {
  if (span.size > 0) {
    if (span.offset < 0 || span.offset + span.size > obs_dim) {
      throw std::invalid_argument("ActorCritic: the encoded span lies outside the observation");
    }
    if (c.spatial.enabled()) {
      spatial = register_module("spatial", SpatialEncoder(c.spatial));
      if (spatial->size3d + spatial->size2d != span.size) {
        throw std::invalid_argument("ActorCritic: the spatial encoder's map shapes do not cover the encoded span");
      }
      if (critic_dim != obs_dim) throw std::invalid_argument("ActorCritic: a spatial critic reads the actor's layout");
      critic_spatial = register_module("critic_spatial", SpatialEncoder(c.spatial));
      const int latent = c.spatial.latent;
      actor = register_module("actor", Mlp(obs_dim - span.size + latent, c.actor_hidden, action_dim));
      critic = register_module("critic", Mlp(critic_dim - span.size + latent, c.critic_hidden, 1));
    } else {
      encoder = register_module("encoder", Mlp(span.size, c.encoder_hidden, c.latent));
      actor = register_module("actor", Mlp(obs_dim - span.size + c.latent, c.actor_hidden, action_dim));
      critic = register_module("critic", Mlp(critic_dim, c.critic_hidden, 1));
    }
  } else {
    actor = register_module("actor", Mlp(obs_dim, c.actor_hidden, action_dim));
    critic = register_module("critic", Mlp(critic_dim, c.critic_hidden, 1));
  }
  log_std = register_parameter("log_std", torch::full({action_dim}, std::log(c.init_std)));
  if (c.max_std > 0) max_log_std = std::log(c.max_std);
}

void ActorCriticImpl::project_std() {
  if (max_log_std >= 1e30) return;
  torch::NoGradGuard guard;
  log_std.clamp_max_(max_log_std);
}

torch::Tensor ActorCriticImpl::latent(const torch::Tensor& obs) {
  if (!has_encoder()) return {};
  const auto span = obs.narrow(1, encoded.offset, encoded.size);
  return has_spatial() ? spatial->forward(span) : encoder->forward(span);
}

torch::Tensor ActorCriticImpl::value(const torch::Tensor& critic_obs) {
  if (!has_spatial()) return critic->forward(critic_obs).squeeze(-1);
  const int64_t d = critic_obs.size(1);
  const auto before = critic_obs.narrow(1, 0, encoded.offset);
  const auto after = critic_obs.narrow(1, encoded.offset + encoded.size, d - encoded.offset - encoded.size);
  const auto z = critic_spatial->forward(critic_obs.narrow(1, encoded.offset, encoded.size));
  return critic->forward(torch::cat({before, after, z}, 1)).squeeze(-1);
}

torch::Tensor ActorCriticImpl::action_mean_with_latent(const torch::Tensor& obs, const torch::Tensor& z) {
  const int64_t d = obs.size(1);
  const auto before = obs.narrow(1, 0, encoded.offset);
  const auto after = obs.narrow(1, encoded.offset + encoded.size, d - encoded.offset - encoded.size);
  return actor->forward(torch::cat({before, after, z}, 1));
}

torch::Tensor ActorCriticImpl::action_mean(const torch::Tensor& obs) {
  if (!has_encoder()) return actor->forward(obs);
  return action_mean_with_latent(obs, latent(obs));
}

namespace {

int conv_out(int n, int k, int s) { return (n - k) / s + 1; }

}  // namespace

ConvEncoder2dImpl::ConvEncoder2dImpl(int in, int h, int w, const ConvEncoderConfig& c) {
  convs = torch::nn::Sequential();
  int ch = in;
  for (size_t i = 0; i < c.channels.size(); ++i) {
    convs->push_back(torch::nn::Conv2d(torch::nn::Conv2dOptions(ch, c.channels[i], c.kernels[i]).stride(c.strides[i])));
    convs->push_back(torch::nn::ELU());
    ch = c.channels[i];
    h = conv_out(h, c.kernels[i], c.strides[i]);
    w = conv_out(w, c.kernels[i], c.strides[i]);
    largest_activation = std::max<int64_t>(largest_activation, int64_t{ch} * h * w);
  }
  if (h < 1 || w < 1) throw std::invalid_argument("ConvEncoder2d: the input is too small for the conv stack");
  register_module("convs", convs);
  project = register_module("project", torch::nn::Linear(ch * h * w, c.latent));
}

torch::Tensor channels_last(const torch::Tensor& x) {
  if (x.suggest_memory_format() == at::MemoryFormat::ChannelsLast) return x;
  if (x.size(1) > 1) return x.contiguous(at::MemoryFormat::ChannelsLast);
  // one channel: nchw and nhwc memory are the same, and contiguous(ChannelsLast) leaves the
  // tensor as it is, strides that say nchw included; only the strides must change
  const auto c = x.contiguous();
  const int64_t H = c.size(2), W = c.size(3);
  return c.as_strided(c.sizes(), {H * W, 1, W, 1});
}

torch::Tensor ConvEncoder2dImpl::forward(const torch::Tensor& input) {
  const torch::Tensor x = channels_last(input);
  const int64_t piece = std::max<int64_t>(1, piece_bytes / (largest_activation * int64_t{sizeof(float)}));
  if (x.size(0) <= piece) return project->forward(convs->forward(x).flatten(1));
  std::vector<torch::Tensor> out;
  for (const torch::Tensor& p : x.split(piece)) out.push_back(project->forward(convs->forward(p).flatten(1)));
  return torch::cat(out);
}

ConvEncoder3dImpl::ConvEncoder3dImpl(int in, int d, int h, int w, const ConvEncoderConfig& c) {
  convs = torch::nn::Sequential();
  int ch = in;
  for (size_t i = 0; i < c.channels.size(); ++i) {
    convs->push_back(torch::nn::Conv3d(torch::nn::Conv3dOptions(ch, c.channels[i], c.kernels[i]).stride(c.strides[i])));
    convs->push_back(torch::nn::ELU());
    ch = c.channels[i];
    d = conv_out(d, c.kernels[i], c.strides[i]);
    h = conv_out(h, c.kernels[i], c.strides[i]);
    w = conv_out(w, c.kernels[i], c.strides[i]);
  }
  if (d < 1 || h < 1 || w < 1) throw std::invalid_argument("ConvEncoder3d: the input is too small for the conv stack");
  register_module("convs", convs);
  project = register_module("project", torch::nn::Linear(ch * d * h * w, c.latent));
}

torch::Tensor ConvEncoder3dImpl::forward(const torch::Tensor& x) {
  return project->forward(convs->forward(x).flatten(1));
}

SpatialEncoderImpl::SpatialEncoderImpl(const SpatialEncoderConfig& c) : config(c) {
  const auto& a = c.shape3d;
  const auto& b = c.shape2d;
  size3d = a[0] * a[1] * a[2];
  size2d = c.channels2d() * b[0] * b[1];
  map3d = register_module("map3d", ConvEncoder2d(a[2], a[0], a[1], c.map3d));
  map25d = register_module("map25d", ConvEncoder2d(c.channels2d(), b[0], b[1], c.map25d));
  fuse = register_module("fuse", torch::nn::Linear(c.map3d.latent + c.map25d.latent, c.latent));
}

torch::Tensor SpatialEncoderImpl::forward(const torch::Tensor& maps) {
  const int64_t B = maps.size(0);
  const auto& a = config.shape3d;
  const auto& b = config.shape2d;
  // (B, x, y, z) -> (B, z, x, y): height as channels, and in memory already channels-last, the
  // layout the encoders run in (channels_last)
  const auto m3 = maps.narrow(1, 0, size3d).contiguous().view({B, a[0], a[1], a[2]}).permute({0, 3, 1, 2});
  // M_2.5D and any further channels after it: (B, channels, x, y)
  const auto m2 = maps.narrow(1, size3d, size2d).contiguous().view({B, config.channels2d(), b[0], b[1]});
  const auto f = torch::cat({torch::elu(map3d->forward(m3)), torch::elu(map25d->forward(m2))}, 1);
  return fuse->forward(f);
}

LatentPolicyImpl::LatentPolicyImpl(int obs_dim, int off, int sz, const std::vector<int>& enc_hidden, int latent,
                                   const std::vector<int>& bb_hidden, int out_dim)
    : offset(off), size(sz) {
  encoder = register_module("encoder", Mlp(sz, enc_hidden, latent));
  backbone = register_module("backbone", Mlp(obs_dim - sz + latent, bb_hidden, out_dim));
}

torch::Tensor LatentPolicyImpl::encode(const torch::Tensor& obs) { return encoder->forward(obs.narrow(1, offset, size)); }

torch::Tensor LatentPolicyImpl::forward_with_latent(const torch::Tensor& obs, const torch::Tensor& z) {
  const int64_t d = obs.size(1);
  const auto before = obs.narrow(1, 0, offset), after = obs.narrow(1, offset + size, d - offset - size);
  return backbone->forward(torch::cat({before, after, z}, 1));
}

torch::Tensor LatentPolicyImpl::forward(const torch::Tensor& obs) { return forward_with_latent(obs, encode(obs)); }

torch::Tensor distillation_loss(const torch::Tensor& a, const torch::Tensor& a_label, const torch::Tensor& z,
                                const torch::Tensor& z_label) {
  auto loss = (a - a_label).pow(2).sum(-1).mean();
  if (z.defined() && z_label.defined()) loss = loss + (z - z_label).pow(2).sum(-1).mean();
  return loss;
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
    // convolutions the same way, with fan_in = in_channels x kernel volume
    torch::Tensor w, b;
    if (auto* c2 = m->as<torch::nn::Conv2d>()) w = c2->weight, b = c2->bias;
    if (auto* c3 = m->as<torch::nn::Conv3d>()) w = c3->weight, b = c3->bias;
    if (w.defined()) {
      const double bound = 1.0 / std::sqrt(static_cast<double>(w[0].numel()));
      w.uniform_(-bound, bound, gen);
      b.uniform_(-bound, bound, gen);
    }
    // a gru's weights and biases: pytorch's default, U(+-1/sqrt(hidden)) (it drew them from the
    // global rng, so two students of one seed started apart)
    if (auto* gru = m->as<torch::nn::GRU>()) {
      const double bound = 1.0 / std::sqrt(static_cast<double>(gru->options.hidden_size()));
      for (auto& p : gru->parameters()) p.uniform_(-bound, bound, gen);
    }
  }
}

void append_tensor(SafetensorsFile& file, const std::string& name, const torch::Tensor& t) {
  NamedTensor nt;
  nt.name = name;
  const auto c = t.detach().to(torch::kFloat32).contiguous();
  for (int64_t d : c.sizes()) nt.shape.push_back(d);
  nt.data.assign(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
  file.tensors.push_back(std::move(nt));
}

int append_mlp(SafetensorsFile& file, const std::string& prefix, const Mlp& mlp) {
  int k = 0;
  for (auto& m : mlp->layers->children()) {
    if (auto* lin = m->as<torch::nn::Linear>()) {
      append_tensor(file, prefix + "." + std::to_string(k) + ".weight", lin->weight);
      append_tensor(file, prefix + "." + std::to_string(k) + ".bias", lin->bias);
      ++k;
    }
  }
  return k;
}

void copy_mlp_from_file(const SafetensorsFile& f, const std::string& prefix, Mlp& mlp, const std::string& origin) {
  torch::NoGradGuard guard;
  int k = 0;
  for (auto& child : mlp->layers->children()) {
    auto* lin = child->as<torch::nn::Linear>();
    if (lin == nullptr) continue;
    const std::string w = fmt::format("{}.{}.weight", prefix, k), b = fmt::format("{}.{}.bias", prefix, k);
    if (!f.has(w) || !f.has(b)) throw Error(fmt::format("{} has no layer {} ({})", origin, k, w));
    const NamedTensor& W = f.at(w);
    const NamedTensor& B = f.at(b);
    if (W.shape != std::vector<int64_t>(lin->weight.sizes().begin(), lin->weight.sizes().end())) {
      throw Error(fmt::format("{}: {} is {}, the network's layer is {}", origin, w, fmt::join(W.shape, " x "),
                              fmt::join(lin->weight.sizes(), " x ")));
    }
    lin->weight.copy_(torch::from_blob(const_cast<float*>(W.data.data()), lin->weight.sizes(), torch::kFloat32));
    lin->bias.copy_(torch::from_blob(const_cast<float*>(B.data.data()), {B.shape[0]}, torch::kFloat32));
    ++k;
  }
  if (f.has(fmt::format("{}.{}.weight", prefix, k))) {
    throw Error(fmt::format("{} has more {} layers than the network ({})", origin, prefix, k));
  }
}

namespace {

void append_convs(SafetensorsFile& file, const std::string& prefix, const torch::nn::Sequential& convs,
                  const torch::nn::Linear& project) {
  int k = 0;
  for (auto& m : convs->children()) {
    torch::Tensor w, b;
    if (auto* c2 = m->as<torch::nn::Conv2d>()) w = c2->weight, b = c2->bias;
    if (auto* c3 = m->as<torch::nn::Conv3d>()) w = c3->weight, b = c3->bias;
    if (!w.defined()) continue;
    append_tensor(file, prefix + "." + std::to_string(k) + ".weight", w);
    append_tensor(file, prefix + "." + std::to_string(k) + ".bias", b);
    ++k;
  }
  append_tensor(file, prefix + ".project.weight", project->weight);
  append_tensor(file, prefix + ".project.bias", project->bias);
}

}  // namespace

void append_conv_encoder(SafetensorsFile& file, const std::string& prefix, const ConvEncoder2d& encoder) {
  append_convs(file, prefix, encoder->convs, encoder->project);
}

void append_spatial(SafetensorsFile& file, const std::string& prefix, const SpatialEncoder& encoder) {
  append_convs(file, prefix + ".map3d", encoder->map3d->convs, encoder->map3d->project);
  append_convs(file, prefix + ".map25d", encoder->map25d->convs, encoder->map25d->project);
  append_tensor(file, prefix + ".fuse.weight", encoder->fuse->weight);
  append_tensor(file, prefix + ".fuse.bias", encoder->fuse->bias);
}

torch::Tensor bytes_tensor(const std::string& s) {
  auto t = torch::empty({static_cast<int64_t>(s.size())}, torch::kUInt8);
  if (!s.empty()) std::memcpy(t.data_ptr<uint8_t>(), s.data(), s.size());
  return t;
}

std::string tensor_bytes(const torch::Tensor& t) {
  const auto c = t.contiguous();
  return std::string(reinterpret_cast<const char*>(c.data_ptr<uint8_t>()), c.numel());
}

}  // namespace hipan
