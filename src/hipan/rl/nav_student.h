// hipan's high-level student pi_H^S (SPEC §5, paper Sec. IV-B): it sees
// o = (o_D, o_p^H, x_m_hat, p_g^B), no maps and no sub-goals. a recurrent
// spatial-perception estimator (a cnn over the depth image, then a gru over
// [its features, the rest of o]) estimates the teacher's spatial latent z_s;
// a backbone of the teacher's form maps (o_p^H, x_m_hat, p_g^B, z_s_hat) to
// the command. the backbone starts as a copy of the teacher's, and the
// student's non-depth inputs are normalised with the teacher's statistics,
// so that copy reads what the teacher's did.
//
// trained by dagger (ross et al. 2011) on the runner: the student acts (the
// teacher's command instead with probability beta, decaying), the teacher
// labels c and z_s from the privileged state with the final goal, the
// chunks of T steps go into an aggregated dataset, and the student regresses
// onto them by truncated back-propagation through time over each chunk.
#pragma once

#include <torch/torch.h>

#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "hipan/core/config.h"
#include "hipan/rl/metrics_log.h"
#include "hipan/rl/modules.h"
#include "hipan/rl/policy_file.h"
#include "hipan/rl/runner.h"
#include "hipan/rl/student.h"
#include "hipan/rl/vec_env.h"

namespace hipan {

struct NavStudentNetworkConfig {
  ConvEncoderConfig cnn{{16, 32, 32}, {5, 3, 3}, {2, 2, 2}, 64};  // the depth image -> features (ours)
  int memory{64};                                                  // the gru's state (ours)
};

/// The student network over normalised observations laid out as navigation_student_layout.
struct NavStudentImpl : torch::nn::Module {
  /// depth (h, w): the image's shape; rest: the values after it (o_p^H, x_m, p_g^B); latent: z_s;
  /// backbone: the teacher's actor hidden sizes.
  NavStudentImpl(int depth_height, int depth_width, int rest, int latent, const std::vector<int>& backbone,
                 int action_dim, const NavStudentNetworkConfig& config);
  struct Output {
    torch::Tensor action, latent;  // (T x N x action_dim), (T x N x latent)
  };
  /// obs (T x N x obs_dim), memory (1 x N x memory), dones (T x N): an episode that ended at step t
  /// starts t + 1 with a cleared memory. memory is advanced to after the last step.
  Output forward(const torch::Tensor& obs, torch::Tensor& memory, const torch::Tensor& dones);
  torch::Tensor initial_memory(int64_t n) const { return torch::zeros({1, n, memory_dim}); }
  ConvEncoder2d cnn{nullptr};
  torch::nn::GRU gru{nullptr};
  torch::nn::Linear head{nullptr};
  Mlp backbone{nullptr};
  int depth_height{0}, depth_width{0}, rest{0}, memory_dim{0};
};
TORCH_MODULE(NavStudent);

/// The student as a hipan-policy/1 file (the torch-free PolicyFile runs it with a memory): the
/// normaliser (mean, var over the observation), the layout and extra metadata.
SafetensorsFile nav_student_file(const NavStudent& student, const ObsLayout& layout, const torch::Tensor& mean,
                                 const torch::Tensor& var, double eps, const std::map<std::string, std::string>& metadata);

/// A fresh student for `teacher` over a depth image (h x w) followed by `rest` values: its weights
/// drawn from `gen`, the backbone a copy of the teacher's actor. What DAgger starts from, and what
/// `hipan bench onboard` times before a student ships (a forward pass's time does not depend on
/// the weights' values).
NavStudent initial_nav_student(const PolicyFile& teacher, int h, int w, int rest, int action_dim,
                               const NavStudentNetworkConfig& config, torch::Generator& gen);

/// Copies an exported policy's actor (actor.k.weight / .bias) into an mlp of the same shape;
/// refuses a file whose layers do not match.
void copy_actor_from_file(const PolicyFile& file, Mlp& mlp);

/// The student's fixed normaliser from the teacher's: the depth image as it is (mean 0, scale 1),
/// every other slice with the statistics of the teacher's slice of the same name (goal_body reads
/// subgoal_body's). Returns mean and var over the student's layout.
std::pair<torch::Tensor, torch::Tensor> student_normalizer_from_teacher(const PolicyFile& teacher,
                                                                        const ObsLayout& student);

/// The teacher is models/highlevel/teacher.safetensors' kind; steps_per_env is one chunk, also the
/// truncated-bptt length; the loss is ||c - c_hat||^2 + latent_weight ||z_s - z_s_hat||^2 (SPEC §5).
struct NavStudentTrainConfig : DaggerSettings {
  NavStudentTrainConfig() {
    steps_per_env = 32;
    beta_decay = 0.9;
    learning_rate = 5e-4;
  }
  int dataset_chunks{32};         // the aggregated dataset keeps the newest chunks
  int updates_per_iteration{4};   // gradient steps per iteration, each on chunks_per_batch random chunks
  int chunks_per_batch{2};        // chunks stacked along the batch in one gradient step
  double backbone_lr_scale{1.0};  // the backbone's learning rate over the perception's (it starts as the teacher's)
  NavStudentNetworkConfig network;

  static NavStudentTrainConfig from_config(const ConfigReader& c);
};

class NavStudentTrainer : public TrainingAlgorithm {
 public:
  /// group: the run's ranks (issue #47), as StudentTrainer's.
  NavStudentTrainer(VecEnv& env, const NavStudentTrainConfig& config, std::filesystem::path out_dir,
                    ProcessGroup* group = process_group());
  void train(bool progress = true);
  void resume();
  void save_checkpoint(const std::filesystem::path& path) const;
  void load_checkpoint(const std::filesystem::path& path);
  void export_policy(const std::filesystem::path& path) const;

  int iteration() const override { return iteration_; }
  double wall_s() const override { return wall_s_; }
  int64_t samples() const { return samples_; }
  double beta() const;
  /// The last fit's loss terms, each the share of its label's variance left unexplained: c, z_s.
  std::array<double, 2> last_losses() const { return losses_; }
  /// The share of episodes ended in the last iterations that reached the goal (the env's
  /// "success" extra, decayed), the student acting with probability 1 - beta.
  double recent_success() const { return success_; }
  NavStudent& student() { return student_; }
  torch::Tensor normalize(const torch::Tensor& obs) const { return (obs - mean_) / (var_.sqrt() + eps_); }

  void collect() override;
  void learn() override;
  std::string close_iteration(const IterationTime& time) override;
  void save() override;
  std::string summary() const override;
  int rank() const override { return rank_of(group_); }
  std::vector<bool> agree(const std::vector<bool>& flags) override;

 private:
  struct Chunk {
    torch::Tensor obs, action, latent, dones, memory;  // (T x N x ...), memory (1 x N x M) at the start
  };
  std::string metrics_header() const;

  VecEnv& env_;
  NavStudentTrainConfig config_;
  std::filesystem::path out_;
  ProcessGroup* group_{nullptr};
  torch::Generator gen_;
  std::shared_ptr<const PolicyFile> teacher_;
  NavStudent student_{nullptr};
  torch::Tensor mean_, var_;
  double eps_{1e-2};
  std::unique_ptr<torch::optim::Adam> optimizer_;
  torch::Tensor memory_;  // the acting student's (1 x N x M)
  std::deque<Chunk> dataset_;
  int iteration_{0};
  int64_t samples_{0};
  double wall_s_{0}, success_{0}, success_weight_{0};
  std::array<double, 2> losses_{};
  std::map<std::string, double> extras_;  // this iteration's, for the metrics row
  MetricsLog metrics_;
};

}  // namespace hipan
