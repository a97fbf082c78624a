// the low-level student pi_L^S (SPEC §4): it sees o = [o_p^H, c] (H frames of
// proprioception, newest first, and the command). a domain estimator maps
// o_p^H to z_d_hat, a motion estimator maps o_p^10 to x_m_hat, and a backbone of
// the teacher's form maps (o_p, c, x_m_hat, z_d_hat) to the action. it is
// trained by dagger (ross et al. 2011) on its own roll-outs labelled by the
// teacher, with the paper's loss ||a - a_hat||^2 + ||z_d - z_d_hat||^2 +
// ||x_m - x_m_hat||^2.
//
// the student reads the teacher's normalisation: every history frame is
// normalised with the teacher's o_p statistics, the command with its c
// statistics, and x_m_hat estimates the teacher's normalised x_m, so the
// backbone starts as a copy of the teacher's.
#pragma once

#include <torch/torch.h>

#include <deque>
#include <map>
#include <filesystem>
#include <string>

#include "hipan/core/config.h"
#include "hipan/rl/modules.h"
#include "hipan/rl/policy_file.h"
#include "hipan/rl/trainer.h"
#include "hipan/rl/vec_env.h"

namespace hipan {

/// The teacher rebuilt in libtorch from its exported file (batched labels for dagger).
struct TorchTeacher {
  /// Refuses a file without a domain encoder or without proprioception, command and motion slices.
  static TorchTeacher from_file(const PolicyFile& file);
  struct Labels {
    torch::Tensor action, latent, motion;  // motion: x_m as the teacher's backbone reads it (normalised)
  };
  /// Labels for raw teacher states s (N x teacher obs_dim).
  Labels label(const torch::Tensor& state);
  torch::Tensor normalize(const torch::Tensor& state) const { return (state - mean) / (var.sqrt() + eps); }

  torch::Tensor mean, var;
  double eps{1e-2};
  Mlp encoder{nullptr}, actor{nullptr};
  std::vector<int> actor_hidden;
  ObsLayout layout;
  ObsSlice proprioception, command, motion;
  int enc_offset{0}, enc_size{0}, latent{0};
};

struct StudentNetworkConfig {
  int motion_history{10};                    // o_p^10 -> x_m_hat (SPEC §4)
  std::vector<int> domain_hidden{256, 128};  // o_p^H -> z_d_hat
  std::vector<int> motion_hidden{128, 64};
};

/// The student network; its backbone has the teacher's hidden sizes.
struct HistoryStudentImpl : torch::nn::Module {
  HistoryStudentImpl(int frame, int history, int command, int motion_dim, int latent, const std::vector<int>& backbone,
                     int action_dim, const StudentNetworkConfig& config);
  struct Output {
    torch::Tensor action, latent, motion;
  };
  /// obs: normalised student observations (B x (history * frame + command)).
  Output forward(const torch::Tensor& obs);
  Mlp domain{nullptr}, motion{nullptr}, backbone{nullptr};
  int frame{0}, history{0}, command{0}, motion_history{0};
};
TORCH_MODULE(HistoryStudent);

/// The variance-scaled distillation term: mean over channels and batch of (a - b)^2 / var, var one
/// value per channel (StudentTrainConfig::loss_scale "variance").
torch::Tensor unexplained_share(const torch::Tensor& a, const torch::Tensor& b, const torch::Tensor& var);

/// A distillation run's checkpoint, the students' shared format: the model, the optimiser and the
/// generator (archived), the counters, the env's state, the metrics, and named extra tensors.
struct DistillationCheckpoint {
  std::vector<double> counters;
  std::string env_state, metrics;
  std::map<std::string, torch::Tensor> extra;
  int world_size{1};  // the ranks of the run that wrote it (issue #47; 1 before)
};
/// Writes atomically (a temporary file, then a rename).
void save_distillation_checkpoint(const std::filesystem::path& path, const torch::nn::Module& model,
                                  const torch::optim::Optimizer& optimizer, const torch::Generator& gen,
                                  const DistillationCheckpoint& parts);
/// Loads the model, the optimiser and the generator in place and returns the rest (`extra_names`
/// into extra); a missing, corrupted or incompatible file is an Error naming it.
DistillationCheckpoint load_distillation_checkpoint(const std::filesystem::path& path, torch::nn::Module& model,
                                                    torch::optim::Optimizer& optimizer, torch::Generator& gen,
                                                    const std::vector<std::string>& extra_names = {});

/// What every DAgger run reads from its `dagger` section, the low level's and the high level's
/// students alike. Each student's config sets its own defaults.
struct DaggerSettings : RunSettings {
  std::filesystem::path teacher;  // the teacher's exported policy
  int steps_per_env{24};          // one roll-out (the high level: one chunk) per iteration
  double beta_start{1.0};         // the probability that the teacher's action is executed
  double beta_decay{0.8};         // beta_k = beta_start * decay^k
  double learning_rate{1e-3};
  double max_grad_norm{1.0};
  double latent_weight{1.0};      // the loss's latent term (SPEC §4, §5: 1)
  /// Reads these keys of `d` (the dagger section), each checked; a bad one is an Error naming it.
  void read_dagger_settings(const ConfigReader& d);
};

struct StudentTrainConfig : DaggerSettings {
  int64_t dataset_size{100000};    // the aggregated dataset keeps the newest samples
  int updates_per_iteration{8};
  int minibatch{4096};
  double motion_weight{1.0};       // the loss's third term (SPEC §4: 1)
  /// How the three terms are put in one unit (issue #19):
  ///  - raw: each the squared error summed over its channels, in the label's own units (the
  ///    network's raw action, z_d, the teacher-normalised x_m): v1-v7;
  ///  - variance: each the mean over its channels of the squared error over the label's variance
  ///    in the dataset, the share of the label's variance left unexplained (0: perfect, 1: no
  ///    better than its mean), so that no term weighs more for its units or its channel count.
  std::string loss_scale{"raw"};
  StudentNetworkConfig network;
  std::vector<std::string> motion_channels;  // names of x_m's values in the logs (else their indices)

  static StudentTrainConfig from_config(const ConfigReader& c);
};

class StudentTrainer : public TrainingAlgorithm {
 public:
  /// group: the run's ranks (issue #47), as PpoTrainer's: each rank its own envs and dataset, the
  /// gradients averaged; rank 0 writes the run's files, each rank > 0 its checkpoint in DIR/ranks/.
  StudentTrainer(VecEnv& env, const StudentTrainConfig& config, std::filesystem::path out_dir,
                 ProcessGroup* group = process_group());
  void train(bool progress = true);
  void resume();
  void save_checkpoint(const std::filesystem::path& path) const;
  void load_checkpoint(const std::filesystem::path& path);
  /// student.safetensors (hipan-policy/1 with the two estimators) and the motion estimator alone,
  /// its output in x_m's units (m/s, m, rad): motion_estimator.safetensors.
  void export_policy(const std::filesystem::path& student, const std::filesystem::path& motion) const;

  int iteration() const override { return iteration_; }
  double wall_s() const override { return wall_s_; }
  int64_t samples() const { return samples_; }
  double recent_return() const;
  /// The last fit's mean loss terms: action, latent, motion.
  std::array<double, 3> last_losses() const { return losses_; }
  HistoryStudent& student() { return student_; }
  TorchTeacher& teacher() { return teacher_; }
  torch::Tensor normalize(const torch::Tensor& obs) const { return (obs - mean_) / std_; }

  void collect() override;
  void fit();

  // --- the runner's algorithm (rl/runner.h) ---
  void learn() override { fit(); }
  std::string close_iteration(const IterationTime& time) override;
  void save() override;
  std::string summary() const override;
  int rank() const override { return rank_of(group_); }
  std::vector<bool> agree(const std::vector<bool>& flags) override;

 private:
  void write_logs() const;

  VecEnv& env_;
  StudentTrainConfig config_;
  std::filesystem::path out_;
  ProcessGroup* group_{nullptr};
  torch::Generator gen_;
  TorchTeacher teacher_;
  HistoryStudent student_{nullptr};
  torch::Tensor mean_, std_;  // the student observation's fixed normalisation (from the teacher)
  std::unique_ptr<torch::optim::Adam> optimizer_;
  // the aggregated dataset, a ring of dataset_size rows
  torch::Tensor d_obs_, d_action_, d_latent_, d_motion_;
  int64_t d_next_{0}, d_count_{0};
  int iteration_{0};
  int64_t samples_{0};
  double wall_s_{0};
  EpisodeTracker episodes_;
  std::array<double, 3> losses_{};
  std::map<std::string, double> extras_;
  MetricsLog metrics_;
};

}  // namespace hipan
