// dataset aggregation (ross et al. 2011) for students that see less than
// their teacher: the student acts (the teacher's action is mixed in with
// probability beta, on a decaying schedule), the teacher labels every student
// observation, the labels go into a bounded dataset, and the student regresses
// onto them (the sum of mses over the action and, where given, a latent; SPEC
// §4, §5). recurrent students train with truncated back-propagation through
// time over the stored chunks.
#pragma once

#include <torch/torch.h>

#include <deque>
#include <functional>

#include "hipan/rl/modules.h"
#include "hipan/rl/runner.h"
#include "hipan/rl/vec_env.h"

namespace hipan {

/// A recurrent student: a gru memory over its observations, then an mlp head.
/// With latent_dim > 0 the head also estimates the teacher's latent (the last latent_dim outputs).
struct RecurrentStudentImpl : torch::nn::Module {
  RecurrentStudentImpl(int obs_dim, int action_dim, int memory, const std::vector<int>& head, int latent_dim = 0);
  /// obs (T x N x obs_dim), h0 (1 x N x memory), dones (T x N) reset the memory after a step;
  /// returns (T x N x (action_dim + latent_dim)) and the final memory in h.
  torch::Tensor forward(const torch::Tensor& obs, torch::Tensor& h, const torch::Tensor& dones);
  torch::nn::GRU gru{nullptr};
  Mlp head{nullptr};
  int memory{0}, action_dim{0}, latent_dim{0};
};
TORCH_MODULE(RecurrentStudent);

struct DaggerConfig {
  int iterations{40};         // for the runner's RunSettings
  int steps_per_env{32};      // one chunk: also the truncated-bptt length
  double beta_start{1.0};     // teacher-action probability at iteration 0
  double beta_decay{0.9};     // beta_k = beta_start * decay^k
  int dataset_chunks{24};     // the aggregated dataset keeps the newest chunks
  int epochs{2};
  double learning_rate{1e-3};
  double max_grad_norm{1.0};
  int memory{64};
  std::vector<int> head{64, 64};
  int latent_dim{0};  // > 0: the student also regresses the teacher's latent (SPEC §4, §5)
};

/// What the teacher says about a batch of privileged observations: the action (N x action_dim)
/// and, for students that estimate it, the teacher's latent (N x latent_dim; undefined if none).
struct TeacherLabels {
  torch::Tensor action, latent;
};

/// The teacher: labels from the critic (privileged) observations (N x critic_dim).
using Teacher = std::function<TeacherLabels(const torch::Tensor& privileged)>;

/// DAgger for a recurrent student of any env whose critic observation the teacher reads, as an
/// algorithm of the one training loop (rl/runner.h: run_training).
class DaggerTrainer : public TrainingAlgorithm {
 public:
  /// Checkpoints go to out/checkpoint.pt.
  DaggerTrainer(VecEnv& env, Teacher teacher, const DaggerConfig& config, uint64_t seed, std::filesystem::path out);
  // --- the runner's algorithm ---
  /// A chunk of the student's roll-out, the teacher's action mixed in with probability beta_k.
  void collect() override;
  /// The student fitted to the aggregated dataset.
  void learn() override { fit(); }
  std::string close_iteration(const IterationTime& time) override;
  /// The student, its optimiser and generator, atomically (save_distillation_checkpoint).
  void save() override;
  int iteration() const override { return iteration_; }
  double wall_s() const override { return wall_s_; }
  std::string summary() const override;
  /// Mean episode return of the student acting alone (beta = 0) over `steps` env steps.
  double evaluate(int steps);
  double last_loss() const { return last_loss_; }
  /// The latent estimate's squared error over the variance of the latent, on the dataset's
  /// newest chunk (1 = no better than the mean; 0 without latents).
  double latent_error() const { return latent_error_; }
  RecurrentStudent& student() { return student_; }

 private:
  struct Chunk {
    torch::Tensor obs, labels, latents, dones, h0;
  };
  Chunk collect_chunk(double beta);
  void fit();

  VecEnv& env_;
  Teacher teacher_;
  DaggerConfig config_;
  torch::Generator gen_;
  RecurrentStudent student_{nullptr};
  std::unique_ptr<torch::optim::Adam> optimizer_;
  torch::Tensor hidden_;  // (1 x N x memory) the acting student's memory
  std::deque<Chunk> dataset_;
  double last_loss_{0}, latent_error_{0};
  std::filesystem::path out_;
  int iteration_{0};
  double wall_s_{0};
};

}  // namespace hipan
