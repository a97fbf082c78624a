#include "hipan/rl/data_parallel.h"

#include <fmt/format.h>

#include <cmath>

#include "hipan/core/error.h"

namespace hipan {

namespace {

torch::Tensor flat(const std::vector<torch::Tensor>& tensors, torch::Dtype type = torch::kFloat32) {
  std::vector<torch::Tensor> parts;
  for (const auto& t : tensors) parts.push_back(t.detach().reshape({-1}).to(type));
  return torch::cat(parts).contiguous();
}

void unflat(const torch::Tensor& buffer, const std::vector<torch::Tensor>& tensors) {
  torch::NoGradGuard guard;
  int64_t at = 0;
  for (const auto& t : tensors) {
    const int64_t n = t.numel();
    t.copy_(buffer.slice(0, at, at + n).view(t.sizes()).to(t.scalar_type()));
    at += n;
  }
}

}  // namespace

void broadcast_tensors(ProcessGroup* group, const std::vector<torch::Tensor>& tensors) {
  if (group == nullptr || tensors.empty()) return;
  // by type, so that a double (a normaliser's count) travels whole
  std::vector<torch::Tensor> singles, doubles;
  for (const auto& t : tensors) (t.scalar_type() == torch::kFloat64 ? doubles : singles).push_back(t);
  if (!singles.empty()) {
    auto buffer = flat(singles);
    group->broadcast(buffer.data_ptr<float>(), static_cast<size_t>(buffer.numel()));
    unflat(buffer, singles);
  }
  if (!doubles.empty()) {
    auto buffer = flat(doubles, torch::kFloat64);
    group->broadcast(buffer.data_ptr<double>(), static_cast<size_t>(buffer.numel()));
    unflat(buffer, doubles);
  }
}

bool average_gradients(ProcessGroup* group, const std::vector<torch::Tensor>& params, bool finite, double& kl) {
  if (group == nullptr) return finite;
  std::vector<torch::Tensor> parts;
  for (const auto& p : params) {
    const auto& g = p.grad();
    parts.push_back(finite && g.defined() ? g.reshape({-1}) : torch::zeros({p.numel()}));
  }
  parts.push_back(torch::tensor({finite ? 0.0f : 1.0f, static_cast<float>(kl)}));
  auto buffer = torch::cat(parts).contiguous();
  group->all_reduce_sum(buffer.data_ptr<float>(), static_cast<size_t>(buffer.numel()));
  const int64_t n = buffer.numel();
  const bool all_finite = buffer[n - 2].item<float>() == 0.0f;
  kl = buffer[n - 1].item<double>() / group->size();
  if (!all_finite) return false;
  buffer.div_(static_cast<double>(group->size()));
  int64_t at = 0;
  torch::NoGradGuard guard;
  for (const auto& p : params) {
    const int64_t k = p.numel();
    auto g = buffer.slice(0, at, at + k).view(p.sizes());
    if (p.grad().defined()) {
      p.mutable_grad().copy_(g);
    } else {
      p.mutable_grad() = g.clone();
    }
    at += k;
  }
  return true;
}

void update_normalizers(ProcessGroup* group, const std::vector<Normalizer*>& norms,
                        const std::vector<torch::Tensor>& xs) {
  if (group == nullptr) {
    for (size_t k = 0; k < norms.size(); ++k) (*norms[k])->update(xs[k]);
    return;
  }
  // each rank's count, sum and sum of squares over the normalised dims, pooled in double
  std::vector<torch::Tensor> parts, selected;
  for (size_t k = 0; k < norms.size(); ++k) {
    const auto& nz = (*norms[k])->normalized;
    const auto x = (nz.defined() ? xs[k].index_select(1, nz) : xs[k]).to(torch::kFloat64);
    selected.push_back(x);
    parts.push_back(torch::tensor({static_cast<double>(x.size(0))}, torch::kFloat64));
    parts.push_back(x.sum(0));
    parts.push_back(x.pow(2).sum(0));
  }
  auto buffer = torch::cat(parts).contiguous();
  group->all_reduce_sum(buffer.data_ptr<double>(), static_cast<size_t>(buffer.numel()));
  int64_t at = 0;
  for (size_t k = 0; k < norms.size(); ++k) {
    const int64_t d = selected[k].size(1);
    const double n = buffer[at].item<double>();
    const auto sum = buffer.slice(0, at + 1, at + 1 + d), sq = buffer.slice(0, at + 1 + d, at + 1 + 2 * d);
    at += 1 + 2 * d;
    if (n == 0) continue;
    const auto mean = sum / n;
    const auto var = (sq / n - mean.pow(2)).clamp_min(0.0);
    (*norms[k])->fold(n, mean.to(torch::kFloat32), var.to(torch::kFloat32));
  }
}

torch::Tensor normalize_across_ranks(ProcessGroup* group, const torch::Tensor& x) {
  if (group == nullptr) return (x - x.mean()) / (x.std() + 1e-8);
  const auto xd = x.to(torch::kFloat64);
  double s[3] = {static_cast<double>(x.numel()), xd.sum().item<double>(), xd.pow(2).sum().item<double>()};
  group->all_reduce_sum(s, 3);
  const double mean = s[1] / s[0];
  const double var = std::max(0.0, (s[2] - s[0] * mean * mean) / std::max(1.0, s[0] - 1));  // unbiased, as x.std()
  return (x - mean) / (std::sqrt(var) + 1e-8);
}

std::vector<bool> any_rank(ProcessGroup* group, const std::vector<bool>& flags) {
  if (group == nullptr) return flags;
  std::vector<double> v(flags.begin(), flags.end());
  group->all_reduce_max(v.data(), v.size());
  std::vector<bool> out;
  for (double x : v) out.push_back(x > 0);
  return out;
}

std::filesystem::path rank_checkpoint_path(const std::filesystem::path& dir, const ProcessGroup* group) {
  if (rank_of(group) == 0) return dir / "checkpoint.pt";
  return dir / "ranks" / (std::to_string(group->rank()) + ".pt");
}

void require_world_size(int written, const ProcessGroup* group, const std::string& origin) {
  const int now = world_size_of(group);
  if (written != now) {
    throw UsageError(fmt::format("{}: written by a run of {} rank{}, resumed with {} (WORLD_SIZE): resume with the "
                                 "same world size (a curriculum's state is per rank)",
                                 origin, written, written == 1 ? "" : "s", now));
  }
}

void check_replicas_agree(ProcessGroup* group, const std::vector<torch::Tensor>& params) {
  if (group == nullptr) return;
  const auto buffer = flat(params, torch::kFloat64);
  // (sum, sum of squares) and their negatives: the max of each pair over the ranks gives max and -min
  double v[4] = {buffer.sum().item<double>(), buffer.pow(2).sum().item<double>(), 0, 0};
  v[2] = -v[0], v[3] = -v[1];
  group->all_reduce_max(v, 4);
  const double tol = 1e-9 * (1 + std::abs(v[1]));
  if (v[0] + v[2] > tol || v[1] + v[3] > tol) {
    throw Error(fmt::format("{}the ranks' parameters differ (sums {} .. {}, sums of squares {} .. {}): the replicas "
                            "diverged",
                            rank_prefix(group), -v[2], v[0], -v[3], v[1]));
  }
}

}  // namespace hipan
