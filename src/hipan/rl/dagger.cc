#include "hipan/rl/dagger.h"

#include <ATen/CPUGeneratorImpl.h>

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "hipan/rl/student.h"

namespace hipan {

RecurrentStudentImpl::RecurrentStudentImpl(int obs_dim, int actions, int mem, const std::vector<int>& head_sizes,
                                           int latent)
    : memory(mem), action_dim(actions), latent_dim(latent) {
  gru = register_module("gru", torch::nn::GRU(torch::nn::GRUOptions(obs_dim, mem)));
  head = register_module("head", Mlp(mem, head_sizes, actions + latent));
}

torch::Tensor RecurrentStudentImpl::forward(const torch::Tensor& obs, torch::Tensor& h, const torch::Tensor& dones) {
  const int64_t T = obs.size(0);
  std::vector<torch::Tensor> outs;
  for (int64_t t = 0; t < T; ++t) {
    auto [y, h_new] = gru->forward(obs[t].unsqueeze(0), h);
    outs.push_back(head->forward(y[0]));
    // an episode boundary wipes the memory for the next step
    h = h_new * (1.0 - dones[t]).view({1, -1, 1});
  }
  return torch::stack(outs);
}

DaggerTrainer::DaggerTrainer(VecEnv& env, Teacher teacher, const DaggerConfig& c, uint64_t seed, std::filesystem::path out)
    : env_(env), teacher_(std::move(teacher)), config_(c), gen_(at::make_generator<at::CPUGeneratorImpl>(seed)),
      out_(std::move(out)) {
  student_ = RecurrentStudent(env.obs_layout().size(), env.action_dim(), c.memory, c.head, c.latent_dim);
  init_linear_layers(*student_, gen_);
  optimizer_ = std::make_unique<torch::optim::Adam>(student_->parameters(), torch::optim::AdamOptions(c.learning_rate));
  hidden_ = torch::zeros({1, env.num_envs(), c.memory});
}

void DaggerTrainer::collect() {
  const double beta = config_.beta_start * std::pow(config_.beta_decay, iteration_);
  dataset_.push_back(collect_chunk(beta));
  if (static_cast<int>(dataset_.size()) > config_.dataset_chunks) dataset_.pop_front();
}

std::string DaggerTrainer::close_iteration(const IterationTime& time) {
  ++iteration_;
  wall_s_ += time.total();
  return summary();
}

std::string DaggerTrainer::summary() const { return fmt::format("loss {:.4f}", last_loss_); }

void DaggerTrainer::save() {
  std::filesystem::create_directories(out_);
  DistillationCheckpoint parts;
  parts.counters = {static_cast<double>(iteration_), wall_s_};
  save_distillation_checkpoint(out_ / "checkpoint.pt", *student_, *optimizer_, gen_, parts);
}

DaggerTrainer::Chunk DaggerTrainer::collect_chunk(double beta) {
  const int N = env_.num_envs(), T = config_.steps_per_env, A = env_.action_dim();
  const int od = env_.obs_layout().size(), cd = env_.critic_layout().size();
  std::vector<float> obs(static_cast<size_t>(N) * od), crit(static_cast<size_t>(N) * cd);
  Chunk chunk;
  chunk.h0 = hidden_.detach().clone();
  chunk.obs = torch::zeros({T, N, od});
  chunk.labels = torch::zeros({T, N, A});
  if (config_.latent_dim > 0) chunk.latents = torch::zeros({T, N, config_.latent_dim});
  chunk.dones = torch::zeros({T, N});
  StepResult res;
  torch::NoGradGuard guard;
  for (int t = 0; t < T; ++t) {
    env_.observe(obs.data(), crit.data());
    const auto o = torch::from_blob(obs.data(), {N, od}).clone();
    const auto c = torch::from_blob(crit.data(), {N, cd}).clone();
    const TeacherLabels labels = teacher_(c);
    const auto& label = labels.action;
    auto h = hidden_;
    const auto zero = torch::zeros({1, N});
    const auto mine = student_->forward(o.unsqueeze(0), h, zero)[0].narrow(1, 0, A);
    hidden_ = h;
    // the teacher acts instead with probability beta, per env
    const auto use_teacher = (torch::rand({N, 1}, gen_) < beta).to(torch::kFloat32);
    const auto act = (use_teacher * label + (1 - use_teacher) * mine).contiguous();
    env_.step(act.data_ptr<float>(), res);
    std::vector<float> done(N);
    for (int i = 0; i < N; ++i) done[i] = res.terminated[i] || res.truncated[i];
    const auto d = torch::from_blob(done.data(), {N}).clone();
    hidden_ = hidden_ * (1.0 - d).view({1, -1, 1});
    chunk.obs[t] = o;
    chunk.labels[t] = label;
    if (config_.latent_dim > 0) chunk.latents[t] = labels.latent;
    chunk.dones[t] = d;
  }
  return chunk;
}

void DaggerTrainer::fit() {
  double total = 0;
  int n = 0;
  for (int e = 0; e < config_.epochs; ++e) {
    const auto order = torch::randperm(static_cast<int64_t>(dataset_.size()), gen_);
    for (int64_t k = 0; k < order.size(0); ++k) {
      const Chunk& c = dataset_[order[k].item<int64_t>()];
      auto h = c.h0;
      const auto out = student_->forward(c.obs, h, c.dones);
      const int A = env_.action_dim();
      torch::Tensor loss;
      if (config_.latent_dim > 0) {
        const auto z = out.narrow(2, A, config_.latent_dim);
        loss = distillation_loss(out.narrow(2, 0, A), c.labels, z, c.latents);
        if (&c == &dataset_.back()) {
          // the share of the latent's variance the estimate leaves unexplained
          latent_error_ = ((z - c.latents).pow(2).mean() / (c.latents.var() + 1e-12)).item<double>();
        }
      } else {
        loss = distillation_loss(out, c.labels);
      }
      optimizer_->zero_grad();
      loss.backward();
      torch::nn::utils::clip_grad_norm_(student_->parameters(), config_.max_grad_norm);
      optimizer_->step();
      total += loss.item<double>();
      ++n;
    }
  }
  last_loss_ = n ? total / n : 0;
}

double DaggerTrainer::evaluate(int steps) {
  const int N = env_.num_envs(), A = env_.action_dim(), od = env_.obs_layout().size(), cd = env_.critic_layout().size();
  std::vector<float> obs(static_cast<size_t>(N) * od), crit(static_cast<size_t>(N) * cd);
  std::vector<int> all(N);
  for (int i = 0; i < N; ++i) all[i] = i;
  env_.reset(all);
  auto h = torch::zeros({1, N, config_.memory});
  std::vector<double> ret(N, 0);
  double sum = 0;
  int episodes = 0;
  StepResult res;
  torch::NoGradGuard guard;
  for (int s = 0; s < steps; ++s) {
    env_.observe(obs.data(), crit.data());
    const auto o = torch::from_blob(obs.data(), {1, N, od}).clone();
    const auto act = student_->forward(o, h, torch::zeros({1, N}))[0].narrow(1, 0, A).contiguous();
    env_.step(act.data_ptr<float>(), res);
    for (int i = 0; i < N; ++i) {
      ret[i] += res.rewards[i];
      if (res.terminated[i] || res.truncated[i]) {
        sum += ret[i];
        ret[i] = 0;
        ++episodes;
        h.index_put_({0, i}, 0.0);
      }
    }
  }
  return episodes ? sum / episodes : 0;
}

}  // namespace hipan
