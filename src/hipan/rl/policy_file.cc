#include "hipan/rl/policy_file.h"

#include <Eigen/Core>
#include <cmath>
#include <nlohmann/json.hpp>

#include "hipan/core/error.h"
#include "hipan/core/files.h"

namespace hipan {

using nlohmann::json;

namespace {
// a weight tensor (out x in, row-major as safetensors stores it) seen by eigen; the layers run in
// float through eigen's vectorised products (as libtorch computes them: float, not double; the
// same on every run and thread count)
using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
}  // namespace

PolicyFile PolicyFile::load(const std::filesystem::path& path) { return parse(read_file(path), path.string()); }

PolicyFile PolicyFile::parse(const std::string& bytes, const std::string& origin) {
  PolicyFile p;
  p.origin_ = origin;
  p.file_ = parse_safetensors(bytes, origin);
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
  auto chain = [&](const std::string& prefix, int n, int in, Chain& c) {
    for (int k = 0; k < n; ++k) {
      const std::string w = prefix + "." + std::to_string(k) + ".weight", b = prefix + "." + std::to_string(k) + ".bias";
      if (!p.file_.has(w) || !p.file_.has(b)) fail("missing tensor " + w + " or " + b);
      const NamedTensor& W = p.file_.at(w);
      const NamedTensor& B = p.file_.at(b);
      if (W.shape.size() != 2 || W.shape[1] != in || B.shape.size() != 1 || B.shape[0] != W.shape[0]) {
        fail("tensor " + w + " has shape mismatching the layer before it");
      }
      c.weights.push_back(&W);
      c.biases.push_back(&B);
      in = static_cast<int>(W.shape[0]);
    }
    return in;
  };
  auto add_estimator = [&](const std::string& name, const std::string& prefix, const json& e) {
    Estimator est;
    est.name = name;
    est.offset = e.value("offset", 0);
    est.size = e.value("size", 0);
    est.out = e.value("out", e.value("latent", 0));
    if (est.size <= 0 || est.offset < 0 || est.offset + est.size > p.obs_dim_) {
      fail("estimator '" + name + "' reads a span outside obs_dim");
    }
    const int out = chain(prefix, e.value("layers", 0), est.size, est.chain);
    if (est.chain.weights.empty() || out != est.out) fail("estimator '" + name + "' does not produce its output size");
    p.estimators_.push_back(std::move(est));
  };
  auto span = [&](int offset, int size) {
    if (size > 0) p.inputs_.push_back({offset, size, -1});
  };
  const json enc = arch.value("encoder", json::object());
  // a conv stack prefix.k.{weight,bias} over an input (c, d, h, w), then prefix.project
  auto conv_net = [&](const std::string& prefix, const json& spec, std::array<int, 4> input, ConvNet& net) {
    net.input = input;
    const auto strides = spec.value("strides", std::vector<int>{});
    int c = input[0], d = input[1], h = input[2], w = input[3];
    for (size_t k = 0; k < strides.size(); ++k) {
      const std::string wn = prefix + "." + std::to_string(k) + ".weight", bn = prefix + "." + std::to_string(k) + ".bias";
      if (!p.file_.has(wn) || !p.file_.has(bn)) fail("missing tensor " + wn + " or " + bn);
      const NamedTensor& W = p.file_.at(wn);
      const NamedTensor& B = p.file_.at(bn);
      const size_t rank = W.shape.size();
      const bool is3d = rank == 5;
      if ((rank != 4 && rank != 5) || (rank == 4 && d != 1) || W.shape[1] != c || B.shape.size() != 1 || B.shape[0] != W.shape[0] ||
          strides[k] < 1) {
        fail("tensor " + wn + " has a shape mismatching the layer before it");
      }
      const int kd = is3d ? static_cast<int>(W.shape[2]) : 1;
      const int kh = static_cast<int>(W.shape[rank - 2]), kw = static_cast<int>(W.shape[rank - 1]);
      d = (d - kd) / strides[k] + 1, h = (h - kh) / strides[k] + 1, w = (w - kw) / strides[k] + 1;
      if (d < 1 || h < 1 || w < 1) fail("convolution " + wn + " leaves no output");
      c = static_cast<int>(W.shape[0]);
      net.layers.push_back({&W, &B, strides[k]});
    }
    const std::string pw = prefix + ".project.weight", pb = prefix + ".project.bias";
    if (!p.file_.has(pw) || !p.file_.has(pb)) fail("missing tensor " + pw);
    net.project_w = &p.file_.at(pw), net.project_b = &p.file_.at(pb);
    if (net.project_w->shape.size() != 2 || net.project_w->shape[1] != static_cast<int64_t>(c) * d * h * w) {
      fail("tensor " + pw + " does not take the convolutions' output");
    }
    return static_cast<int>(net.project_w->shape[0]);
  };
  if (arch.contains("spatial")) {
    const json sp = arch["spatial"];
    Estimator est;
    est.name = "spatial";
    est.offset = sp.value("offset", -1);
    est.size = sp.value("size", 0);
    const auto a = sp.value("shape3d", std::vector<int>{}), b = sp.value("shape2d", std::vector<int>{});
    const int channels2d = sp.value("channels2d", 1);  // M_2.5D and the channels after it (files before issue #44: 1)
    if (a.size() != 3 || b.size() != 2 || channels2d < 1 || est.offset < 0 || est.offset + est.size > p.obs_dim_ ||
        a[0] * a[1] * a[2] + channels2d * b[0] * b[1] != est.size) {
      fail("the spatial encoder's map shapes do not match its span of the observation");
    }
    if (sp.value("map3d_encoding", "") != "height_channels") fail("spatial.map3d_encoding must be height_channels");
    auto net = std::make_shared<Spatial>();
    // M_3D as (z, x, y): the height cells are the channels of a 2d convolution over (x, y)
    const int f3 = conv_net("spatial.map3d", sp.value("map3d", json::object()), {a[2], 1, a[0], a[1]}, net->net3d);
    const int f2 = conv_net("spatial.map25d", sp.value("map25d", json::object()), {channels2d, 1, b[0], b[1]}, net->net2d);
    if (!p.file_.has("spatial.fuse.weight") || !p.file_.has("spatial.fuse.bias")) fail("missing tensor spatial.fuse");
    net->fuse_w = &p.file_.at("spatial.fuse.weight"), net->fuse_b = &p.file_.at("spatial.fuse.bias");
    if (net->fuse_w->shape.size() != 2 || net->fuse_w->shape[1] != f3 + f2) fail("spatial.fuse does not take both halves");
    est.out = static_cast<int>(net->fuse_w->shape[0]);
    est.spatial = std::move(net);
    p.estimators_.push_back(std::move(est));
    const Estimator& e = p.estimators_.back();
    span(0, e.offset);
    span(e.offset + e.size, p.obs_dim_ - e.offset - e.size);
    p.inputs_.push_back({0, 0, 0});
    p.latent_ = 0;
  } else if (arch.contains("estimators") || arch.contains("recurrent")) {
    if (arch.contains("recurrent")) {
      // the depth image through a conv stack, a gru over [elu(its features), spans], a linear head
      const json rc = arch["recurrent"];
      const json dp = rc.value("depth", json::object());
      Estimator est;
      est.name = rc.value("name", "");
      const std::string pre = est.name + ".";
      const int h = dp.value("height", 0), w = dp.value("width", 0);
      est.offset = dp.value("offset", -1);
      est.size = h * w;
      if (est.name.empty() || h < 1 || w < 1 || est.offset < 0 || est.offset + est.size > p.obs_dim_) {
        fail("the recurrent estimator's depth image lies outside obs_dim");
      }
      auto r = std::make_shared<Recurrent>();
      r->input = conv_net(pre + "cnn", dp, {1, 1, h, w}, r->cnn);
      for (const auto& in : rc.value("inputs", json::array())) {
        const int off = in.value("offset", -1), size = in.value("size", 0);
        if (off < 0 || size <= 0 || off + size > p.obs_dim_) fail("a recurrent input span lies outside obs_dim");
        r->spans.push_back({off, size});
        r->input += size;
      }
      r->memory = rc.value("memory", 0);
      auto tensor = [&](const std::string& name, std::vector<int64_t> shape) {
        if (!p.file_.has(pre + name)) fail("missing tensor " + pre + name);
        const NamedTensor& t = p.file_.at(pre + name);
        if (t.shape != shape) fail("tensor " + pre + name + " has a shape mismatching the recurrent estimator");
        return &t;
      };
      const int64_t m = r->memory, gates = 3 * m;
      if (m < 1) fail("the recurrent estimator needs a memory of at least 1");
      r->w_ih = tensor("gru.weight_ih", {gates, r->input});
      r->w_hh = tensor("gru.weight_hh", {gates, m});
      r->b_ih = tensor("gru.bias_ih", {gates});
      r->b_hh = tensor("gru.bias_hh", {gates});
      if (!p.file_.has(pre + "head.weight")) fail("missing tensor " + pre + "head.weight");
      est.out = static_cast<int>(p.file_.at(pre + "head.weight").shape.at(0));
      r->head_w = tensor("head.weight", {est.out, m});
      r->head_b = tensor("head.bias", {est.out});
      p.recurrent_ = std::move(r);
      p.recurrent_estimator_ = static_cast<int>(p.estimators_.size());
      p.estimators_.push_back(std::move(est));
    }
    for (const auto& e : arch.value("estimators", json::array())) {
      add_estimator(e.value("name", ""), "estimator." + e.value("name", ""), e);
    }
    for (const auto& in : arch.value("backbone_inputs", json::array())) {
      if (in.contains("estimator")) {
        const std::string name = in["estimator"].get<std::string>();
        int k = 0;
        while (k < static_cast<int>(p.estimators_.size()) && p.estimators_[k].name != name) ++k;
        if (k == static_cast<int>(p.estimators_.size())) fail("backbone input names no estimator '" + name + "'");
        p.inputs_.push_back({0, 0, k});
      } else {
        const int off = in.value("offset", -1), size = in.value("size", 0);
        if (off < 0 || size <= 0 || off + size > p.obs_dim_) fail("a backbone input span lies outside obs_dim");
        span(off, size);
      }
    }
    const std::string latent = arch.value("latent", "");
    for (int k = 0; k < static_cast<int>(p.estimators_.size()); ++k) {
      if (p.estimators_[k].name == latent) p.latent_ = k;
    }
  } else if (enc.value("size", 0) > 0) {
    add_estimator("encoder", "encoder", enc);
    const Estimator& e = p.estimators_.back();
    span(0, e.offset);
    span(e.offset + e.size, p.obs_dim_ - e.offset - e.size);
    p.inputs_.push_back({0, 0, 0});
    p.latent_ = 0;
  } else {
    span(0, p.obs_dim_);
  }
  int in = 0;
  for (const Input& i : p.inputs_) in += i.estimator >= 0 ? p.estimators_[i.estimator].out : i.size;
  in = chain("actor", layers, in, p.actor_);
  if (layers == 0 || in != p.action_dim_) fail("the last layer does not produce action_dim outputs");
  p.normalize_ = norm.value("enabled", true);
  p.eps_ = norm.value("eps", 1e-2);
  for (const char* n : {"obs_norm.mean", "obs_norm.var"}) {
    if (!p.file_.has(n) || p.file_.at(n).numel() != p.obs_dim_) fail(std::string("tensor ") + n + " must have obs_dim values");
  }
  p.mean_ = &p.file_.at("obs_norm.mean");
  p.var_ = &p.file_.at("obs_norm.var");
  p.norm_scale_.resize(p.obs_dim_);
  for (int i = 0; i < p.obs_dim_; ++i) {
    p.norm_scale_[i] = static_cast<float>(1.0 / (std::sqrt(static_cast<double>(p.var_->data[i])) + p.eps_));
  }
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

// elu in place, as e^v - 1 below zero on eigen's vectorised exp: libm's expm1, a call a value, was a
// fifth of a batched pass (issue #46); the two differ by ~1e-7 near zero
template <typename M>
void elu(M&& y) {
  y = (y.array() > 0.0f).select(y.array(), y.array().exp() - 1.0f).matrix();
}

// linear layers with elu between them and none after the last
std::vector<float> run_mlp(const std::vector<const NamedTensor*>& ws, const std::vector<const NamedTensor*>& bs,
                           std::vector<float> x) {
  // y = W x + b
  for (size_t k = 0; k < ws.size(); ++k) {
    const NamedTensor& W = *ws[k];
    const int out = static_cast<int>(W.shape[0]), in = static_cast<int>(W.shape[1]);
    std::vector<float> y(out);
    Eigen::Map<Eigen::VectorXf> yv(y.data(), out);
    yv.noalias() = Eigen::Map<const RowMajor>(W.data.data(), out, in) * Eigen::Map<const Eigen::VectorXf>(x.data(), in);
    yv += Eigen::Map<const Eigen::VectorXf>(bs[k]->data.data(), out);
    if (k + 1 < ws.size()) elu(yv);
    x = std::move(y);
  }
  return x;
}

// run_mlp over a batch: one observation a column
Eigen::MatrixXf run_mlp_batch(const std::vector<const NamedTensor*>& ws, const std::vector<const NamedTensor*>& bs,
                              Eigen::MatrixXf x) {
  for (size_t k = 0; k < ws.size(); ++k) {
    const NamedTensor& W = *ws[k];
    const int out = static_cast<int>(W.shape[0]), in = static_cast<int>(W.shape[1]);
    Eigen::MatrixXf y(out, x.cols());
    y.noalias() = Eigen::Map<const RowMajor>(W.data.data(), out, in) * x;
    y.colwise() += Eigen::Map<const Eigen::VectorXf>(bs[k]->data.data(), out);
    if (k + 1 < ws.size()) elu(y);
    x = std::move(y);
  }
  return x;
}

}  // namespace

void PolicyFile::act_batch(const float* obs, int n, float* out) const {
  if (recurrent_) throw Error(origin_ + ": a recurrent policy: act_batch runs feed-forward policies only");
  for (const Estimator& e : estimators_) {
    if (e.spatial) throw Error(origin_ + ": a spatial encoder ('" + e.name + "'): act_batch runs mlp policies only");
  }
  if (n <= 0) return;
  Eigen::MatrixXf x(obs_dim_, n);
  for (int j = 0; j < n; ++j) normalize_into(obs + static_cast<size_t>(j) * obs_dim_, x.col(j).data());
  int rows = 0;
  for (const Input& i : inputs_) rows += i.estimator >= 0 ? estimators_[i.estimator].out : i.size;
  Eigen::MatrixXf in(rows, n);
  int row = 0;
  for (const Input& i : inputs_) {
    if (i.estimator >= 0) {
      const Estimator& e = estimators_[i.estimator];
      in.middleRows(row, e.out) = run_mlp_batch(e.chain.weights, e.chain.biases, x.middleRows(e.offset, e.size));
      row += e.out;
    } else {
      in.middleRows(row, i.size) = x.middleRows(i.offset, i.size);
      row += i.size;
    }
  }
  Eigen::Map<Eigen::MatrixXf>(out, action_dim_, n) = run_mlp_batch(actor_.weights, actor_.biases, std::move(in));
}

std::vector<float> PolicyFile::normalized(const std::vector<float>& obs) const {
  if (static_cast<int>(obs.size()) != obs_dim_) {
    throw Error(origin_ + ": expected " + std::to_string(obs_dim_) + " observation values, got " +
                std::to_string(obs.size()));
  }
  std::vector<float> x(obs_dim_);
  normalize_into(obs.data(), x.data());
  return x;
}

void PolicyFile::normalize_into(const float* obs, float* x) const {
  // (x - mean) / (sqrt(var) + eps), the reciprocal taken once at load (in double, then float): a
  // division and a square root a value were half of a low-level student's pass (issue #46)
  const Eigen::Map<const Eigen::ArrayXf> o(obs, obs_dim_);
  if (!o.allFinite()) {
    for (int i = 0; i < obs_dim_; ++i) {
      if (!std::isfinite(obs[i])) throw Error(origin_ + ": observation " + std::to_string(i) + " is not finite");
    }
  }
  if (!normalize_) {
    std::copy_n(obs, obs_dim_, x);
    return;
  }
  Eigen::Map<Eigen::ArrayXf>(x, obs_dim_) = (o - Eigen::Map<const Eigen::ArrayXf>(mean_->data.data(), obs_dim_)) *
                                            Eigen::Map<const Eigen::ArrayXf>(norm_scale_.data(), obs_dim_);
}

std::vector<float> PolicyFile::run_conv_net(const ConvNet& net, const float* x) {
  // (c, d, h, w) row-major; each layer: valid padding, its stride, then elu
  std::vector<float> cur(x, x + static_cast<size_t>(net.input[0]) * net.input[1] * net.input[2] * net.input[3]);
  int c = net.input[0], d = net.input[1], h = net.input[2], w = net.input[3];
  for (const ConvLayer& L : net.layers) {
    const auto& sh = L.weight->shape;
    const bool is3d = sh.size() == 5;
    const int oc = static_cast<int>(sh[0]), kd = is3d ? static_cast<int>(sh[2]) : 1;
    const int kh = static_cast<int>(sh[sh.size() - 2]), kw = static_cast<int>(sh[sh.size() - 1]);
    const int s = L.stride;
    const int od = (d - kd) / s + 1, oh = (h - kh) / s + 1, ow = (w - kw) / s + 1;
    // im2col: one column per output position, one row per (input channel, kernel offset); then
    // the layer is one matrix product, W (oc x patch) times the columns (patch x positions)
    const int patch = c * kd * kh * kw, positions = od * oh * ow;
    std::vector<float> cols(static_cast<size_t>(patch) * positions);
    size_t row = 0;
    for (int ci = 0; ci < c; ++ci) {
      for (int a = 0; a < kd; ++a) {
        for (int b = 0; b < kh; ++b) {
          for (int e = 0; e < kw; ++e, ++row) {
            float* dst = cols.data() + row * positions;
            for (int z = 0; z < od; ++z) {
              for (int y = 0; y < oh; ++y) {
                const float* src = cur.data() + ((static_cast<size_t>(ci) * d + z * s + a) * h + y * s + b) * w + e;
                for (int xx = 0; xx < ow; ++xx) *dst++ = src[xx * s];
              }
            }
          }
        }
      }
    }
    std::vector<float> out(static_cast<size_t>(oc) * positions);
    Eigen::Map<RowMajor> o(out.data(), oc, positions);
    o.noalias() = Eigen::Map<const RowMajor>(L.weight->data.data(), oc, patch) * Eigen::Map<const RowMajor>(cols.data(), patch, positions);
    o.colwise() += Eigen::Map<const Eigen::VectorXf>(L.bias->data.data(), oc);
    for (float& v : out) v = v > 0 ? v : std::expm1(v);
    cur = std::move(out);
    c = oc, d = od, h = oh, w = ow;
  }
  return run_mlp({net.project_w}, {net.project_b}, std::move(cur));
}

std::vector<float> PolicyFile::run_spatial(const Spatial& s, const float* maps) const {
  // M_3D is laid out [x][y][z]; the net reads [z][x][y]
  const auto& in3 = s.net3d.input;
  const int nz = in3[0], nx = in3[2], ny = in3[3];
  std::vector<float> zxy(static_cast<size_t>(nz) * nx * ny);
  for (int x = 0; x < nx; ++x) {
    for (int y = 0; y < ny; ++y) {
      for (int z = 0; z < nz; ++z) zxy[(static_cast<size_t>(z) * nx + x) * ny + y] = maps[(static_cast<size_t>(x) * ny + y) * nz + z];
    }
  }
  std::vector<float> f = run_conv_net(s.net3d, zxy.data());
  const std::vector<float> f2 = run_conv_net(s.net2d, maps + zxy.size());
  f.insert(f.end(), f2.begin(), f2.end());
  for (float& v : f) v = v > 0 ? v : std::expm1(v);
  return run_mlp({s.fuse_w}, {s.fuse_b}, std::move(f));
}

std::vector<float> PolicyFile::run_recurrent(const std::vector<float>& x, std::vector<float>& memory) const {
  const Recurrent& r = *recurrent_;
  if (static_cast<int>(memory.size()) != r.memory) {
    throw Error(origin_ + ": expected a memory of " + std::to_string(r.memory) + " values, got " +
                std::to_string(memory.size()));
  }
  std::vector<float> in = run_conv_net(r.cnn, x.data() + estimators_[recurrent_estimator_].offset);
  for (float& v : in) v = v > 0 ? v : std::expm1(v);
  for (const auto& s : r.spans) in.insert(in.end(), x.begin() + s[0], x.begin() + s[0] + s[1]);
  // pytorch's gru, gates in the order (r, z, n): r = sigmoid(W_ir x + b_ir + W_hr h + b_hr),
  // z likewise, n = tanh(W_in x + b_in + r * (W_hn h + b_hn)), h' = (1 - z) n + z h
  const int m = r.memory;
  Eigen::VectorXf gi = Eigen::Map<const RowMajor>(r.w_ih->data.data(), 3 * m, r.input) *
                           Eigen::Map<const Eigen::VectorXf>(in.data(), r.input) +
                       Eigen::Map<const Eigen::VectorXf>(r.b_ih->data.data(), 3 * m);
  Eigen::VectorXf gh = Eigen::Map<const RowMajor>(r.w_hh->data.data(), 3 * m, m) *
                           Eigen::Map<const Eigen::VectorXf>(memory.data(), m) +
                       Eigen::Map<const Eigen::VectorXf>(r.b_hh->data.data(), 3 * m);
  auto sigmoid = [](float v) { return 1.0f / (1.0f + std::exp(-v)); };
  for (int k = 0; k < m; ++k) {
    const float rg = sigmoid(gi[k] + gh[k]), zg = sigmoid(gi[m + k] + gh[m + k]);
    const float n = std::tanh(gi[2 * m + k] + rg * gh[2 * m + k]);
    memory[k] = (1 - zg) * n + zg * memory[k];
  }
  return run_mlp({r.head_w}, {r.head_b}, memory);
}

int PolicyFile::memory_dim() const { return recurrent_ ? recurrent_->memory : 0; }

int PolicyFile::depth_offset() const {
  if (!recurrent_) throw Error(origin_ + ": not a recurrent policy: it reads no depth image");
  return estimators_[recurrent_estimator_].offset;
}

std::array<int, 2> PolicyFile::depth_shape() const {
  if (!recurrent_) throw Error(origin_ + ": not a recurrent policy: it reads no depth image");
  return {recurrent_->cnn.input[2], recurrent_->cnn.input[3]};
}

std::vector<float> PolicyFile::run_estimator(const Estimator& e, const std::vector<float>& x) const {
  if (recurrent_ && &e == &estimators_[recurrent_estimator_]) {
    throw Error(origin_ + ": the recurrent estimator '" + e.name + "' needs the memory: call act(obs, memory)");
  }
  if (e.spatial) return run_spatial(*e.spatial, x.data() + e.offset);
  return run_mlp(e.chain.weights, e.chain.biases, std::vector<float>(x.begin() + e.offset, x.begin() + e.offset + e.size));
}

std::vector<float> PolicyFile::latent(const std::vector<float>& obs) const {
  if (latent_ < 0) return {};
  return run_estimator(estimators_[latent_], normalized(obs));
}

bool PolicyFile::has_estimator(const std::string& name) const {
  for (const Estimator& e : estimators_) {
    if (e.name == name) return true;
  }
  return false;
}

std::vector<float> PolicyFile::estimate(const std::string& name, const std::vector<float>& obs) const {
  for (const Estimator& e : estimators_) {
    if (e.name == name) return run_estimator(e, normalized(obs));
  }
  throw Error(origin_ + ": the policy has no estimator '" + name + "'");
}

std::vector<float> PolicyFile::backbone(const std::vector<float>& x, const std::vector<float>* estimate,
                                        std::vector<float>* latent) const {
  std::vector<float> in;
  for (const Input& i : inputs_) {
    if (i.estimator >= 0 && i.estimator == recurrent_estimator_) {
      in.insert(in.end(), estimate->begin(), estimate->end());
    } else if (i.estimator >= 0) {
      const std::vector<float> z = run_estimator(estimators_[i.estimator], x);
      if (latent != nullptr && i.estimator == latent_) *latent = z;
      in.insert(in.end(), z.begin(), z.end());
    } else {
      in.insert(in.end(), x.begin() + i.offset, x.begin() + i.offset + i.size);
    }
  }
  return run_mlp(actor_.weights, actor_.biases, std::move(in));
}

std::vector<float> PolicyFile::act(const std::vector<float>& obs) const {
  if (recurrent_) throw Error(origin_ + ": a recurrent policy: call act(obs, memory) with the episode's memory");
  return backbone(normalized(obs), nullptr);
}

std::vector<float> PolicyFile::act(const std::vector<float>& obs, std::vector<float>* latent) const {
  if (recurrent_) throw Error(origin_ + ": a recurrent policy: call act(obs, memory) with the episode's memory");
  if (latent == nullptr) return backbone(normalized(obs), nullptr);
  latent->clear();
  const std::vector<float> x = normalized(obs);
  std::vector<float> a = backbone(x, nullptr, latent);
  // a latent estimator the backbone does not read (none today) still gives its output
  if (latent->empty() && latent_ >= 0) *latent = run_estimator(estimators_[latent_], x);
  return a;
}

std::vector<float> PolicyFile::act(const std::vector<float>& obs, std::vector<float>& memory,
                                   std::vector<float>* latent) const {
  if (!recurrent_) throw Error(origin_ + ": not a recurrent policy: it keeps no memory");
  const std::vector<float> x = normalized(obs);
  const std::vector<float> z = run_recurrent(x, memory);
  if (latent != nullptr) *latent = z;
  return backbone(x, &z);
}

std::string PolicyFile::metadata(const std::string& key, const std::string& fallback) const {
  const auto it = file_.metadata.find(key);
  return it == file_.metadata.end() ? fallback : it->second;
}

}  // namespace hipan
