// data-parallel training over a ProcessGroup (issue #47), rsl_rl's multi-gpu way: the parameters
// broadcast from rank 0, the gradients averaged after backward (then clipped), the kl averaged so
// every rank adapts its learning rate alike, the observation normalisers fed every rank's batch.
// Each helper is a no-op (or the one-process computation, bit for bit) without a group.
#pragma once

#include <torch/torch.h>

#include <filesystem>
#include <string>
#include <vector>

#include "hipan/rl/distributed.h"
#include "hipan/rl/modules.h"

namespace hipan {

/// Rank 0's values of `tensors` (parameters, buffers) copied into every rank's.
void broadcast_tensors(ProcessGroup* group, const std::vector<torch::Tensor>& tensors);

/// After a minibatch's backward on every rank: the gradients of `params` replaced by their mean
/// over the ranks, in one all-reduce that also carries the finiteness and the kl. A rank whose
/// loss was not finite (finite = false) contributes no gradient; then every rank skips the step
/// (returns false), so no rank applies what another did not. kl: this rank's, the mean on return.
bool average_gradients(ProcessGroup* group, const std::vector<torch::Tensor>& params, bool finite, double& kl);

/// Folds every rank's batch into each of `norms` (their batches `xs`, one all-reduce for all):
/// what one process with the ranks' batches stacked would fold.
void update_normalizers(ProcessGroup* group, const std::vector<Normalizer*>& norms,
                        const std::vector<torch::Tensor>& xs);

/// (x - mean) / (std + 1e-8) over every rank's x: the advantages' normalisation of one batch.
torch::Tensor normalize_across_ranks(ProcessGroup* group, const torch::Tensor& x);

/// Any rank's flag: the loop's stop and save decisions, agreed on (one all-reduce).
std::vector<bool> any_rank(ProcessGroup* group, const std::vector<bool>& flags);

/// Where this rank's checkpoint lives: DIR/checkpoint.pt for rank 0 (and one process), DIR/ranks/RANK.pt
/// for the others (a distillation run's ranks each keep a whole one: model, optimiser, env, rng).
std::filesystem::path rank_checkpoint_path(const std::filesystem::path& dir, const ProcessGroup* group);
/// Refuses, by name, a checkpoint written by another number of ranks (UsageError).
void require_world_size(int written, const ProcessGroup* group, const std::string& origin);

/// Throws Error when the ranks' parameters differ (their sums and sums of squares disagree): a
/// check at each checkpoint that the replicas stayed one model.
void check_replicas_agree(ProcessGroup* group, const std::vector<torch::Tensor>& params);

}  // namespace hipan
