#include "hipan/rl/policy_file.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "hipan/core/error.h"

namespace hipan {

using nlohmann::json;

PolicyFile PolicyFile::load(const std::filesystem::path& path) {
  PolicyFile p;
  p.origin_ = path.string();
  p.file_ = load_safetensors(path);
  auto fail = [&](const std::string& what) { throw Error(p.origin_ + ": not a hipan policy: " + what); };
  const auto& md = p.file_.metadata;
  if (!md.count("format") || md.at("format") != "hipan-policy/1") fail("metadata 'format' is not \"hipan-policy/1\"");
  json arch, layout, norm;
  try {
    arch = json::parse(md.at("architecture"));
    layout = json::parse(md.at("obs_layout"));
    norm = json::parse(md.at("normalizer"));
  } catch (const std::exception&) {
    fail("metadata 'architecture', 'obs_layout' and 'normalizer' must be json");
  }
  if (arch.value("type", "") != "mlp_gaussian" || arch.value("activation", "") != "elu") {
    fail("architecture must be an elu mlp_gaussian");
  }
  p.obs_dim_ = arch.value("obs_dim", 0);
  p.action_dim_ = arch.value("action_dim", 0);
  const int layers = arch.value("layers", 0);
  p.layout_.name = layout.value("name", "");
  for (const auto& s : layout.value("slices", json::array())) {
    p.layout_.slices.push_back({s.value("name", ""), s.value("offset", 0), s.value("size", 0)});
  }
  if (p.layout_.size() != p.obs_dim_) fail("the observation layout does not add up to obs_dim");
  // a chain of linear layers named prefix.k.weight / prefix.k.bias, from `in` inputs
  auto chain = [&](const std::string& prefix, int n, int in, std::vector<const NamedTensor*>& ws,
                   std::vector<const NamedTensor*>& bs) {
    for (int k = 0; k < n; ++k) {
      const std::string w = prefix + "." + std::to_string(k) + ".weight", b = prefix + "." + std::to_string(k) + ".bias";
      if (!p.file_.has(w) || !p.file_.has(b)) fail("missing tensor " + w + " or " + b);
      const NamedTensor& W = p.file_.at(w);
      const NamedTensor& B = p.file_.at(b);
      if (W.shape.size() != 2 || W.shape[1] != in || B.shape.size() != 1 || B.shape[0] != W.shape[0]) {
        fail("tensor " + w + " has shape mismatching the layer before it");
      }
      ws.push_back(&W);
      bs.push_back(&B);
      in = static_cast<int>(W.shape[0]);
    }
    return in;
  };
  int in = p.obs_dim_;
  const json enc = arch.value("encoder", json::object());
  if (enc.value("size", 0) > 0) {
    p.enc_offset_ = enc.value("offset", 0);
    p.enc_size_ = enc.value("size", 0);
    p.latent_dim_ = enc.value("latent", 0);
    if (p.enc_offset_ < 0 || p.enc_offset_ + p.enc_size_ > p.obs_dim_) fail("the encoder's span lies outside obs_dim");
    const int out = chain("encoder", enc.value("layers", 0), p.enc_size_, p.enc_weights_, p.enc_biases_);
    if (p.enc_weights_.empty() || out != p.latent_dim_) fail("the encoder does not produce its latent size");
    in = p.obs_dim_ - p.enc_size_ + p.latent_dim_;
  }
  in = chain("actor", layers, in, p.weights_, p.biases_);
  if (layers == 0 || in != p.action_dim_) fail("the last layer does not produce action_dim outputs");
  p.normalize_ = norm.value("enabled", true);
  p.eps_ = norm.value("eps", 1e-2);
  for (const char* n : {"obs_norm.mean", "obs_norm.var"}) {
    if (!p.file_.has(n) || p.file_.at(n).numel() != p.obs_dim_) fail(std::string("tensor ") + n + " must have obs_dim values");
  }
  p.mean_ = &p.file_.at("obs_norm.mean");
  p.var_ = &p.file_.at("obs_norm.var");
  return p;
}

void PolicyFile::require_layout(const ObsLayout& expected) const {
  if (!(layout_ == expected)) {
    throw Error(origin_ + ": the policy expects observation layout '" + layout_.name + "' (" +
                std::to_string(layout_.size()) + " values), not '" + expected.name + "' (" +
                std::to_string(expected.size()) + ")");
  }
}

namespace {

// linear layers with elu between them and none after the last
std::vector<float> run_mlp(const std::vector<const NamedTensor*>& ws, const std::vector<const NamedTensor*>& bs,
                           std::vector<float> x) {
  for (size_t k = 0; k < ws.size(); ++k) {
    const NamedTensor& W = *ws[k];
    const int out = static_cast<int>(W.shape[0]), in = static_cast<int>(W.shape[1]);
    std::vector<float> y(out);
    for (int o = 0; o < out; ++o) {
      double acc = bs[k]->data[o];
      const float* row = W.data.data() + static_cast<size_t>(o) * in;
      for (int i = 0; i < in; ++i) acc += static_cast<double>(row[i]) * x[i];
      y[o] = static_cast<float>(k + 1 < ws.size() ? (acc > 0 ? acc : std::expm1(acc)) : acc);
    }
    x = std::move(y);
  }
  return x;
}

}  // namespace

std::vector<float> PolicyFile::normalized(const std::vector<float>& obs) const {
  if (static_cast<int>(obs.size()) != obs_dim_) {
    throw Error(origin_ + ": expected " + std::to_string(obs_dim_) + " observation values, got " +
                std::to_string(obs.size()));
  }
  std::vector<float> x(obs);
  for (int i = 0; i < obs_dim_; ++i) {
    if (!std::isfinite(x[i])) throw Error(origin_ + ": observation " + std::to_string(i) + " is not finite");
    if (normalize_) x[i] = static_cast<float>((x[i] - mean_->data[i]) / (std::sqrt(var_->data[i]) + eps_));
  }
  return x;
}

std::vector<float> PolicyFile::latent(const std::vector<float>& obs) const {
  if (!has_encoder()) return {};
  const std::vector<float> x = normalized(obs);
  return run_mlp(enc_weights_, enc_biases_, std::vector<float>(x.begin() + enc_offset_, x.begin() + enc_offset_ + enc_size_));
}

std::vector<float> PolicyFile::act(const std::vector<float>& obs) const {
  std::vector<float> x = normalized(obs);
  if (has_encoder()) {
    const std::vector<float> z =
        run_mlp(enc_weights_, enc_biases_, std::vector<float>(x.begin() + enc_offset_, x.begin() + enc_offset_ + enc_size_));
    x.erase(x.begin() + enc_offset_, x.begin() + enc_offset_ + enc_size_);
    x.insert(x.end(), z.begin(), z.end());
  }
  return run_mlp(weights_, biases_, std::move(x));
}

std::string PolicyFile::metadata(const std::string& key, const std::string& fallback) const {
  const auto it = file_.metadata.find(key);
  return it == file_.metadata.end() ? fallback : it->second;
}

}  // namespace hipan
