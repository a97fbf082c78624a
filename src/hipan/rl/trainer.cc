#include "hipan/rl/trainer.h"

#include <ATen/CPUGeneratorImpl.h>
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/core/log.h"
#include "hipan/core/progress.h"
#include "hipan/rl/blas_check.h"
#include "hipan/rl/data_parallel.h"
#include "hipan/rl/gae.h"
#include "hipan/rl/policy_file.h"
#include "hipan/rl/safetensors.h"

namespace hipan {

namespace fs = std::filesystem;

TrainConfig TrainConfig::from_config(const ConfigReader& c) {
  TrainConfig t;
  t.read_run_settings(c);
  t.ppo = PpoConfig::from_config(c.child("ppo"));
  return t;
}

namespace {

torch::Tensor from_floats(const std::vector<float>& v, int64_t rows, int64_t cols) {
  return torch::from_blob(const_cast<float*>(v.data()), {rows, cols}, torch::kFloat32).clone();
}

std::string slice_of(const ObsLayout& layout, int index) {
  for (const auto& sl : layout.slices) {
    if (index >= sl.offset && index < sl.offset + sl.size) return sl.name;
  }
  return "?";
}

// a checkpoint's world size (1 when it predates issue #47), and the refusal of another one
void require_world_size(torch::serialize::InputArchive& ar, const ProcessGroup* group, const std::string& origin) {
  torch::Tensor w;
  hipan::require_world_size(ar.try_read("world_size", w) ? static_cast<int>(w.item<int64_t>()) : 1, group, origin);
}

// the episodes' bookkeeping (finished, in flight) and the rng, as a checkpoint holds them
void read_episodes(torch::serialize::InputArchive& ar, EpisodeTracker& episodes, int num_envs, bool resumes) {
  torch::Tensor finished, current;
  ar.read("finished", finished);
  ar.read("current", current);
  std::vector<float> returns, lengths;
  for (int64_t i = 0; i + 1 < finished.numel(); i += 2) {
    returns.push_back(finished[i].item<float>()), lengths.push_back(finished[i + 1].item<float>());
  }
  episodes.restore(returns, lengths);
  if (current.numel() != 2 * num_envs) throw Error("the checkpoint was written for another number of envs");
  const auto cur = current.contiguous();
  const float* c = cur.data_ptr<float>();
  episodes.restore_current(std::vector<float>(c, c + num_envs), std::vector<float>(c + num_envs, c + 2 * num_envs));
  if (!resumes) episodes.clear_current();
}

void write_episodes(torch::serialize::OutputArchive& ar, const EpisodeTracker& episodes) {
  std::vector<float> ep;
  for (const auto& [r, l] : episodes.finished()) ep.push_back(r), ep.push_back(l);
  ar.write("finished", torch::tensor(ep, torch::kFloat32));
  ar.write("current", torch::cat({torch::tensor(episodes.current_returns()), torch::tensor(episodes.current_lengths())}));
}

}  // namespace

EncodedSpan encoded_span(const ObsLayout& layout, const ActorCriticConfig& network) {
  EncodedSpan span;
  if (network.encoder_slices.empty()) return span;
  int end = -1;
  for (const std::string& name : network.encoder_slices) {
    const ObsSlice& sl = layout.at(name);
    if (end < 0) {
      span.offset = sl.offset;
    } else if (sl.offset != end) {
      throw Error(fmt::format("ppo.network.encoder_slices: slice '{}' does not follow the one before it in layout '{}'"
                              " (the encoded slices must be contiguous and in layout order)",
                              name, layout.name));
    }
    end = sl.offset + sl.size;
  }
  span.size = end - span.offset;
  return span;
}

PpoTrainer::PpoTrainer(VecEnv& env, const TrainConfig& config, fs::path out_dir, ProcessGroup* group)
    : env_(env),
      config_(config),
      out_(std::move(out_dir)),
      group_(group),
      gen_(at::make_generator<at::CPUGeneratorImpl>(config.seed + rank_of(group))),
      episodes_(env.num_envs()),
      metrics_("iteration,samples,wall_s,mean_return,mean_episode_length,surrogate_loss,value_loss,entropy,kl,"
               "learning_rate,action_std,samples_per_s,curriculum,rollout_s,update_s") {
  warn_if_reference_blas();
  keep_freed_memory();
  torch::set_num_threads(config.torch_threads);
  limit_blas_threads(config.torch_threads);
  const int od = env.obs_layout().size(), cd = env.critic_layout().size(), ad = env.action_dim();
  policy_ = ActorCritic(od, cd, ad, config.ppo.network, encoded_span(env.obs_layout(), config.ppo.network));
  init_linear_layers(*policy_, gen_);
  obs_norm_ = Normalizer(od);
  critic_norm_ = Normalizer(cd);
  auto identity = [](const ObsLayout& layout, const std::vector<std::string>& names) {
    std::vector<int64_t> idx;
    for (const std::string& n : names) {
      const ObsSlice& sl = layout.at(n);
      for (int k = 0; k < sl.size; ++k) idx.push_back(sl.offset + k);
    }
    return torch::tensor(idx, torch::kInt64);
  };
  identity_obs_ = identity(env.obs_layout(), config.ppo.unnormalized_slices);
  identity_critic_ = identity(env.critic_layout(), config.ppo.unnormalized_slices);
  keep_identity_dims();
  const bool symmetric = config.ppo.symmetry_augmentation || config.ppo.mirror_loss_coef > 0;
  if (symmetric) {
    const Symmetry symmetry = env.symmetry();
    if (symmetry.obs.size() != od || symmetry.critic.size() != cd || symmetry.action.size() != ad) {
      throw Error(fmt::format("ppo.symmetry: task {} has no mirror of its observations and actions", config.task));
    }
    auto tensors = [](const SignedPermutation& m, torch::Tensor* out) {
      out[0] = torch::tensor(m.source, torch::kInt64);
      out[1] = torch::tensor(m.sign, torch::kFloat32);
    };
    tensors(symmetry.obs, mirror_obs_), tensors(symmetry.critic, mirror_critic_);
    tensors(symmetry.action, mirror_action_);
  }
  if (!config.ppo.init_policy.empty()) init_from_policy(config.ppo.init_policy);
  lr_ = config.ppo.learning_rate;
  optimizer_ = std::make_unique<torch::optim::Adam>(policy_->parameters(), torch::optim::AdamOptions(lr_));
  broadcast_tensors(group_, replicated());  // every replica starts as rank 0's
}

std::vector<torch::Tensor> PpoTrainer::replicated() const {
  std::vector<torch::Tensor> t = policy_->parameters();
  for (const Normalizer* n : {&obs_norm_, &critic_norm_}) {
    t.push_back((*n)->mean), t.push_back((*n)->var), t.push_back((*n)->count);
  }
  return t;
}

std::vector<bool> PpoTrainer::agree(const std::vector<bool>& flags) { return any_rank(group_, flags); }

void PpoTrainer::init_from_policy(const fs::path& file) {
  if (!fs::exists(file)) throw UsageError(fmt::format("ppo.init_policy: {} does not exist", file.string()));
  const PolicyFile p = PolicyFile::load(file);
  p.require_layout(env_.obs_layout());
  if (policy_->has_spatial()) throw UsageError("ppo.init_policy: not for a policy with a spatial encoder");
  const SafetensorsFile& f = p.file();
  const std::string origin = "ppo.init_policy " + file.string();
  copy_mlp_from_file(f, "actor", policy_->actor, origin);
  if (policy_->has_encoder() != f.has("encoder.0.weight")) {
    throw UsageError(fmt::format("{}: the file's encoder and ppo.network's encoder_slices disagree", origin));
  }
  if (policy_->has_encoder()) copy_mlp_from_file(f, "encoder", policy_->encoder, origin);
  torch::NoGradGuard guard;
  auto copy = [&](const std::string& name, torch::Tensor& into) {
    const NamedTensor& t = f.at(name);
    if (t.numel() != into.numel()) {
      throw UsageError(fmt::format("{}: {} has {} values, the network {}", origin, name, t.numel(), into.numel()));
    }
    into.copy_(torch::from_blob(const_cast<float*>(t.data.data()), into.sizes(), torch::kFloat32));
  };
  copy("actor.log_std", policy_->log_std);
  copy("obs_norm.mean", obs_norm_->mean);
  copy("obs_norm.var", obs_norm_->var);
  // the normaliser goes on from the observations it has seen, so that a new batch hardly moves it
  const auto norm = nlohmann::json::parse(p.metadata("normalizer", "{}"));
  obs_norm_->count.fill_(norm.value("count", 0.0));
  keep_identity_dims();
}

void PpoTrainer::keep_identity_dims() {
  obs_norm_->keep_identity(identity_obs_);
  critic_norm_->keep_identity(identity_critic_);
}

double PpoTrainer::recent_return() const { return episodes_.mean_return(); }

void PpoTrainer::rollout() {
  const PpoConfig& p = config_.ppo;
  const int N = env_.num_envs(), T = p.steps_per_env, A = env_.action_dim();
  const int od = env_.obs_layout().size(), cd = env_.critic_layout().size();
  std::vector<float> obs(static_cast<size_t>(N) * od), crit(static_cast<size_t>(N) * cd);
  // the roll-out's storage lives across iterations (every row is written below, and the last
  // iteration's batch, its view, has been learnt from): the observations are ~100 MB a tensor,
  // served by mmap, and their fresh pages' faults cost more than the rest of a roll-out's storage
  // (docs/PERFORMANCE.md)
  const bool symmetric = mirror_obs_[0].defined();
  RolloutStorage& st = storage_;
  if (!st.obs.defined() || st.obs.size(0) != T || st.obs.size(1) != N) {
    st.obs = torch::zeros({T, N, od}), st.critic = torch::zeros({T, N, cd}), st.actions = torch::zeros({T, N, A});
    st.rewards = torch::zeros({T, N}), st.dones = torch::zeros({T, N}), st.values = torch::zeros({T, N});
    st.log_probs = torch::zeros({T, N}), st.means = torch::zeros({T, N, A});
    st.mirrored_obs = st.mirrored_critic = torch::Tensor();
  }
  if (symmetric && !st.mirrored_obs.defined()) {
    st.mirrored_obs = torch::zeros({T, N, od}), st.mirrored_critic = torch::zeros({T, N, cd});
  }
  auto &s_obs = st.obs, &s_crit = st.critic, &s_act = st.actions, &s_rew = st.rewards, &s_done = st.dones;
  auto &s_val = st.values, &s_logp = st.log_probs, &s_mu = st.means;
  auto &s_mobs = st.mirrored_obs, &s_mcrit = st.mirrored_critic;
  StepResult res;
  std::map<std::string, double> extras;
  {
    torch::NoGradGuard guard;
    for (int t = 0; t < T; ++t) {
      env_.observe(obs.data(), crit.data());
      for (size_t i = 0; i < obs.size(); ++i) {
        if (!std::isfinite(obs[i])) {
          throw Error(fmt::format("task {}: env {} returned a non-finite observation (value {}, slice '{}')",
                                  config_.task, i / od, i % od, slice_of(env_.obs_layout(), static_cast<int>(i % od))));
        }
      }
      auto o = from_floats(obs, N, od), c = from_floats(crit, N, cd);
      torch::Tensor mo, mc;  // the mirrored robots' observations, before normalisation
      if (symmetric) {
        mo = o.index_select(1, mirror_obs_[0]) * mirror_obs_[1];
        mc = c.index_select(1, mirror_critic_[0]) * mirror_critic_[1];
      }
      if (p.normalize_obs) {
        const auto t0 = std::chrono::steady_clock::now();
        update_normalizers(group_, {&obs_norm_, &critic_norm_}, {o, c});  // every rank's batch (issue #47)
        comm_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        o = obs_norm_->forward(o);
        c = critic_norm_->forward(c);
        if (symmetric) mo = obs_norm_->forward(mo), mc = critic_norm_->forward(mc);
      }
      if (symmetric) s_mobs[t] = mo, s_mcrit[t] = mc;
      const auto mu = policy_->action_mean(o);
      const auto sigma = policy_->action_std();
      const auto a = mu + sigma * torch::randn({N, A}, gen_);
      const auto act = a.contiguous();
      env_.step(act.data_ptr<float>(), res);
      auto r = torch::from_blob(res.rewards.data(), {N}, torch::kFloat32).clone();
      std::vector<float> term(res.terminated.begin(), res.terminated.end());
      std::vector<float> trunc(res.truncated.begin(), res.truncated.end());
      auto tr = torch::from_blob(trunc.data(), {N}, torch::kFloat32).clone();
      auto te = torch::from_blob(term.data(), {N}, torch::kFloat32).clone();
      if (tr.sum().item<float>() > 0) {
        // a time-out is not terminal: bootstrap from the state the episode ended in
        auto fc = from_floats(res.final_critic_obs, N, cd);
        if (p.normalize_obs) fc = critic_norm_->forward(fc);
        r = bootstrap_truncated(r, tr, policy_->value(fc), p.gamma);
      }
      s_obs[t] = o, s_crit[t] = c, s_act[t] = a, s_rew[t] = r, s_done[t] = torch::max(te, tr);
      s_val[t] = policy_->value(c);
      s_logp[t] = gaussian_log_prob(a, mu, sigma);
      s_mu[t] = mu;
      episodes_.record(res);
      for (const auto& [k, v] : res.extras) extras[k] = v;
    }
  }
  env_.observe(obs.data(), crit.data());
  torch::Tensor last_values;
  {
    torch::NoGradGuard guard;
    auto c = from_floats(crit, N, cd);
    if (p.normalize_obs) c = critic_norm_->forward(c);
    last_values = policy_->value(c);
  }
  const auto adv_raw = compute_gae(s_rew, s_val, s_done, last_values, p.gamma, p.lambda);
  batch_.returns = (adv_raw + s_val).reshape({-1});
  auto adv = adv_raw.reshape({-1});
  batch_.advantages = normalize_across_ranks(group_, adv);  // one batch of every rank's samples
  const int64_t B = static_cast<int64_t>(T) * N;
  batch_.obs = s_obs.reshape({B, od});
  batch_.critic = s_crit.reshape({B, cd});
  batch_.actions = s_act.reshape({B, A});
  batch_.values = s_val.reshape({B});
  batch_.log_probs = s_logp.reshape({B});
  batch_.means = s_mu.reshape({B, A});
  if (symmetric) {
    batch_.mirrored_obs = s_mobs.reshape({B, od});
    batch_.mirrored_critic = s_mcrit.reshape({B, cd});
    batch_.mirrored_actions = batch_.actions.index_select(1, mirror_action_[0]) * mirror_action_[1];
    if (p.mirrored_old_log_prob) {
      torch::NoGradGuard guard;
      batch_.mirrored_log_probs =
          gaussian_log_prob(batch_.mirrored_actions, policy_->action_mean(batch_.mirrored_obs), policy_->action_std());
    }
  }
  samples_ += B * world_size_of(group_);  // the run's samples, every rank's
  last_.extras = extras;
}

void PpoTrainer::update() {
  const PpoConfig& p = config_.ppo;
  const auto& b_obs = batch_.obs;
  const auto& b_crit = batch_.critic;
  const auto& b_act = batch_.actions;
  const auto& b_val = batch_.values;
  const auto& b_logp = batch_.log_probs;
  const auto& b_mu = batch_.means;
  const auto& adv = batch_.advantages;
  const auto& returns = batch_.returns;
  const int64_t B = b_obs.size(0);
  const auto old_std = policy_->action_std().detach();
  double sum_s = 0, sum_v = 0, sum_e = 0, sum_kl = 0;
  int updates = 0, nonfinite = 0;
  const int64_t mb = B / p.minibatches;
  if (p.linear_lr) {
    // annealed over the run (cleanrl's anneal_lr): this update's share of what is left
    lr_ = p.learning_rate * std::max(0.0, 1.0 - static_cast<double>(iteration_) / std::max(1, config_.iterations));
    for (auto& group : optimizer_->param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr_);
  }
  const bool augment = p.symmetry_augmentation && batch_.mirrored_obs.defined();
  const bool mirror_loss = p.mirror_loss_coef > 0 && batch_.mirrored_obs.defined();
  // the update's threads: the env's pool is idle now
  const int threads = p.update_threads > 0 ? p.update_threads : config_.torch_threads;
  if (threads != config_.torch_threads) torch::set_num_threads(threads), limit_blas_threads(threads);
  double sum_mirror = 0;
  for (int e = 0; e < p.epochs; ++e) {
    const auto perm = torch::randperm(B, gen_);
    for (int m = 0; m < p.minibatches; ++m) {
      const auto idx = perm.slice(0, m * mb, (m + 1) * mb);
      auto o = b_obs.index_select(0, idx), c = b_crit.index_select(0, idx), a = b_act.index_select(0, idx);
      auto old_logp = b_logp.index_select(0, idx), adv_mb = adv.index_select(0, idx);
      auto old_val = b_val.index_select(0, idx), ret_mb = returns.index_select(0, idx);
      if (augment || mirror_loss) o = torch::cat({o, batch_.mirrored_obs.index_select(0, idx)});
      if (augment) {
        // rsl_rl: the mirrored samples carry the original's advantage, return and (unless
        // mirrored_old_log_prob) old log-probability
        c = torch::cat({c, batch_.mirrored_critic.index_select(0, idx)});
        a = torch::cat({a, batch_.mirrored_actions.index_select(0, idx)});
        old_logp = p.mirrored_old_log_prob ? torch::cat({old_logp, batch_.mirrored_log_probs.index_select(0, idx)})
                                           : old_logp.repeat({2});
        adv_mb = adv_mb.repeat({2}), old_val = old_val.repeat({2});
        ret_mb = ret_mb.repeat({2});
      }
      auto mu = policy_->action_mean(o);
      torch::Tensor mirror_term;
      if (mirror_loss) {
        const auto mu_orig = mu.slice(0, 0, mb);
        const auto target = (mu_orig.index_select(1, mirror_action_[0]) * mirror_action_[1]).detach();
        mirror_term = torch::mse_loss(mu.slice(0, mb, 2 * mb), target);
        if (!augment) mu = mu_orig;
      }
      const auto sigma = policy_->action_std();
      const auto logp = gaussian_log_prob(a, mu, sigma);
      const auto value = policy_->value(c);
      const auto entropy = gaussian_entropy(sigma, mu.size(0));
      const double kl =
          gaussian_kl(b_mu.index_select(0, idx), old_std, mu.slice(0, 0, mb).detach(), sigma.detach()).item<double>();
      const bool warmup = iteration_ < p.critic_warmup;  // the critic alone learns; the actor's kl stays 0
      auto adapt = [&](double minibatch_kl) {
        if (!p.adaptive_lr || warmup) return;
        lr_ = adapt_learning_rate(lr_, minibatch_kl, p.desired_kl);
        for (auto& group : optimizer_->param_groups()) {
          static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr_);
        }
      };
      if (group_ == nullptr) adapt(kl);  // ranks adapt once the kl is every rank's mean, below
      const auto ratio = torch::exp(logp - old_logp);
      if (augment && e == 0 && m == 0) {
        // the share of mirrored samples outside the clip range before the first step (issue #19):
        // 0 with the roll-out policy's mirrored log-probability; with the original's, those the
        // policy's asymmetry puts outside its trust region
        const auto r = ratio.slice(0, mb, 2 * mb).detach();
        last_.extras["mirror_outside_clip"] = ((r - 1.0).abs() > p.clip).to(torch::kFloat32).mean().item<double>();
      }
      const auto ls = surrogate_loss(ratio, adv_mb, p.clip);
      const auto lv = value_loss(value, old_val, ret_mb, p.clip, p.clipped_value_loss);
      auto loss = p.value_coef * lv;
      if (!warmup) {
        loss = loss + ls - p.entropy_coef * entropy.mean();
        if (mirror_loss) loss = loss + p.mirror_loss_coef * mirror_term;
      }
      const bool finite = std::isfinite(loss.item<double>());
      optimizer_->zero_grad();
      if (finite) loss.backward();
      // a diverged minibatch (v8h: a ratio overflowed, the loss went to nan and with it every
      // weight): skipped, counted, never applied; with ranks, skipped by all when one diverged
      double mean_kl = kl;
      const auto t0 = std::chrono::steady_clock::now();
      const bool apply = average_gradients(group_, policy_->parameters(), finite, mean_kl);
      comm_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (!apply) {
        ++nonfinite;
        continue;
      }
      if (group_ != nullptr) adapt(mean_kl);
      if (mirror_loss) sum_mirror += mirror_term.item<double>();
      torch::nn::utils::clip_grad_norm_(policy_->parameters(), p.max_grad_norm);
      optimizer_->step();
      policy_->project_std();
      sum_s += ls.item<double>(), sum_v += lv.item<double>(), sum_e += entropy.mean().item<double>(), sum_kl += kl;
      ++updates;
    }
  }
  if (threads != config_.torch_threads) torch::set_num_threads(config_.torch_threads), limit_blas_threads(config_.torch_threads);
  last_.extras["nonfinite_minibatches"] = nonfinite;
  if (group_ != nullptr) {
    // the iteration's time in the collectives (the normalisers' per step, the gradients' per
    // minibatch), waiting for the slowest rank included (docs/PERFORMANCE.md)
    last_.extras["dist/comm_s"] = comm_s_;
    comm_s_ = 0;
  }
  if (updates == 0) {
    throw Error(fmt::format("train: every minibatch's loss of iteration {} is not finite (the run diverged); the "
                            "checkpoint on disk is the last one saved before it",
                            iteration_ + 1));
  }
  if (mirror_loss) last_.extras["mirror_loss"] = sum_mirror / updates;
  last_.surrogate = sum_s / updates;
  last_.value = sum_v / updates;
  last_.entropy = sum_e / updates;
  last_.kl = sum_kl / updates;
  last_.learning_rate = lr_;
  const auto sigma = policy_->action_std();
  last_.action_std = sigma.mean().item<double>();
  // the joints' spread: a mean at a ceiling hides which joints narrowed (issue #45)
  last_.extras["action_std_min"] = sigma.min().item<double>();
  last_.extras["action_std_max"] = sigma.max().item<double>();
}

void PpoTrainer::write_logs() const {
  if (rank() == 0) metrics_.write(out_ / "metrics.csv");
}

void PpoTrainer::train(bool progress) { run_training(*this, config_, "train " + config_.task, out_, progress); }

std::string PpoTrainer::close_iteration(const IterationTime& time) {
  last_.rollout_s = time.collect_s;
  last_.update_s = time.learn_s;
  wall_s_ += time.total();
  ++iteration_;
  last_.iteration = iteration_;
  last_.samples = samples_;
  last_.wall_s = wall_s_;
  last_.mean_return = episodes_.mean_return();
  last_.mean_length = episodes_.mean_length();
  last_.samples_per_s = static_cast<double>(config_.ppo.steps_per_env) * env_.num_envs() *
                        world_size_of(group_) / time.total();
  double level = 0;
  if (last_.extras.count("curriculum")) level = last_.extras.at("curriculum");
  // the env's logged means follow as columns (MetricsLog: first-seen order, new keys last)
  const std::string row = fmt::format("{},{},{:.3f},{:.4f},{:.2f},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.5g},{:.1f},{:.4g},{:.3f},{:.3f}",
                                      iteration_, samples_, wall_s_, last_.mean_return, last_.mean_length,
                                      last_.surrogate, last_.value, last_.entropy, last_.kl, last_.learning_rate,
                                      last_.action_std, last_.samples_per_s, level, last_.rollout_s, last_.update_s);
  metrics_.add(row, last_.extras, "curriculum");
  write_logs();
  return fmt::format("return {:.1f}, length {:.0f}, {:.0f} samples/s", last_.mean_return, last_.mean_length,
                     last_.samples_per_s);
}

void PpoTrainer::save() {
  check_replicas_agree(group_, policy_->parameters());
  if (rank() != 0) {
    save_rank_state(rank_checkpoint_path(out_, group_));
    return;
  }
  save_checkpoint(out_ / "checkpoint.pt");
  export_policy(out_ / "policy.safetensors");
}

std::string PpoTrainer::summary() const { return fmt::format("return {:.1f}", last_.mean_return); }

void PpoTrainer::save_checkpoint(const fs::path& path) const {
  torch::serialize::OutputArchive ar, model, on, cn, opt;
  policy_->save(model);
  obs_norm_->save(on);
  critic_norm_->save(cn);
  optimizer_->save(opt);
  ar.write("model", model);
  ar.write("obs_norm", on);
  ar.write("critic_norm", cn);
  ar.write("optimizer", opt);
  ar.write("generator", gen_.get_state());
  ar.write("counters", torch::tensor({static_cast<double>(iteration_), static_cast<double>(samples_), wall_s_, lr_},
                                     torch::kFloat64));
  ar.write("world_size", torch::tensor({world_size_of(group_)}, torch::kInt64));
  ar.write("env_state", bytes_tensor(env_.save_state()));
  ar.write("metrics", bytes_tensor(metrics_.serialize()));
  write_episodes(ar, episodes_);
  const fs::path tmp = temp_path_for(path);
  ar.save_to(tmp.string());
  commit_temp_file(tmp, path);
}

void PpoTrainer::load_checkpoint(const fs::path& path) {
  if (!fs::exists(path)) throw Error(path.string() + ": no such checkpoint");
  torch::serialize::InputArchive ar;
  try {
    ar.load_from(path.string());
  } catch (const c10::Error& e) {
    throw Error(path.string() + ": corrupted or incompatible checkpoint (" + std::string(e.what_without_backtrace()) +
                ")");
  }
  load_archive(ar, path.string());
}

namespace {
// the dims of `layout` outside `slices` (those a narrower observation had), in order
torch::Tensor dims_without(const ObsLayout& layout, const std::vector<std::string>& slices) {
  std::vector<int64_t> keep;
  for (const ObsSlice& sl : layout.slices) {
    if (std::find(slices.begin(), slices.end(), sl.name) != slices.end()) continue;
    for (int k = 0; k < sl.size; ++k) keep.push_back(sl.offset + k);
  }
  return torch::tensor(keep, torch::kInt64);
}

// a normaliser's saved size, without loading it
int64_t saved_dim(torch::serialize::InputArchive& norm) {
  torch::Tensor mean;
  norm.read("mean", mean, /*is_buffer=*/true);
  return mean.numel();
}
}  // namespace

bool PpoTrainer::load_widened(torch::serialize::InputArchive& model, torch::serialize::InputArchive& on,
                              torch::serialize::InputArchive& cn, const std::string& origin) {
  const std::vector<std::string>& added = config_.ppo.resume_widening;
  if (added.empty()) return false;
  const ObsLayout &ol = env_.obs_layout(), &cl = env_.critic_layout();
  const int64_t saved = saved_dim(on);
  if (saved == ol.size()) return false;
  const torch::Tensor keep_obs = dims_without(ol, added), keep_critic = dims_without(cl, added);
  const auto& extra = config_.ppo.network.spatial.extra2d;
  for (const std::string& name : added) {
    if (std::find(extra.begin(), extra.end(), name) == extra.end()) {
      throw Error(fmt::format("{}: ppo.resume_widening names '{}', which is not a channel the spatial encoder adds after "
                              "M_2.5D (ppo.network.spatial.slices after the first two)",
                              origin, name));
    }
  }
  if (saved != keep_obs.numel() || saved_dim(cn) != keep_critic.numel()) {
    throw Error(fmt::format("{}: its observation has {} values; this run's has {}, or {} without ppo.resume_widening's "
                            "slices",
                            origin, saved, ol.size(), keep_obs.numel()));
  }
  // the network the checkpoint was written from: this one without the added slices
  ActorCriticConfig narrow = config_.ppo.network;
  auto drop = [&](std::vector<std::string>& names) {
    names.erase(std::remove_if(names.begin(), names.end(),
                               [&](const std::string& n) { return std::find(added.begin(), added.end(), n) != added.end(); }),
                names.end());
  };
  drop(narrow.spatial.extra2d);
  drop(narrow.encoder_slices);
  EncodedSpan span = policy_->encoded;
  span.size -= ol.size() - static_cast<int>(keep_obs.numel());
  ActorCritic old(static_cast<int>(keep_obs.numel()), static_cast<int>(keep_critic.numel()), env_.action_dim(), narrow,
                  span);
  old->load(model);
  Normalizer old_obs(static_cast<int>(keep_obs.numel())), old_critic(static_cast<int>(keep_critic.numel()));
  old_obs->load(on);
  old_critic->load(cn);
  // every weight carries over; a layer that reads the added inputs takes its old ones on the leading
  // input channels and zero on the new (the added slices follow the ones they widen)
  torch::NoGradGuard guard;
  const auto from = old->named_parameters();
  for (auto& item : policy_->named_parameters()) {
    const std::string& name = item.key();
    torch::Tensor& p = item.value();
    const torch::Tensor* o = from.find(name);
    if (o == nullptr) throw Error(fmt::format("{}: no tensor {} to widen from", origin, name));
    if (o->sizes() == p.sizes()) {
      p.copy_(*o);
      continue;
    }
    bool widens = o->dim() == p.dim() && p.dim() >= 2 && o->size(1) < p.size(1);
    for (int64_t d = 0; widens && d < p.dim(); ++d) widens = d == 1 || o->size(d) == p.size(d);
    if (!widens) {
      throw Error(fmt::format("{}: tensor {} cannot widen from ({}) to ({})", origin, name, fmt::join(o->sizes(), " x "),
                              fmt::join(p.sizes(), " x ")));
    }
    p.zero_();
    p.narrow(1, 0, o->size(1)).copy_(*o);
  }
  // the normalisers: the old dims where they now lie, the added at identity (keep_identity_dims)
  for (auto [into, old_norm, keep] : {std::tuple{&obs_norm_, &old_obs, &keep_obs}, {&critic_norm_, &old_critic, &keep_critic}}) {
    (*into)->mean.zero_(), (*into)->var.fill_(1.0);
    (*into)->mean.index_copy_(0, *keep, (*old_norm)->mean);
    (*into)->var.index_copy_(0, *keep, (*old_norm)->var);
    (*into)->count.copy_((*old_norm)->count);
  }
  spdlog::warn("{}: widened by {} input values (ppo.resume_widening: {}); the optimiser starts afresh", origin,
               ol.size() - keep_obs.numel(), fmt::join(added, ", "));
  return true;
}

void PpoTrainer::load_archive(torch::serialize::InputArchive& ar, const std::string& origin) {
  torch::serialize::InputArchive model, on, cn, opt;
  require_world_size(ar, group_, origin);
  try {
    ar.read("model", model);
    ar.read("obs_norm", on);
    ar.read("critic_norm", cn);
    ar.read("optimizer", opt);
    const bool widened = load_widened(model, on, cn, origin);
    if (!widened) {
      policy_->load(model);
      obs_norm_->load(on);
      critic_norm_->load(cn);
    }
    keep_identity_dims();
    if (!widened) optimizer_->load(opt);
    torch::Tensor g, counters, env_state, metrics;
    ar.read("generator", g);
    ar.read("counters", counters);
    ar.read("env_state", env_state);
    ar.read("metrics", metrics);
    iteration_ = static_cast<int>(counters[0].item<double>());
    samples_ = static_cast<int64_t>(counters[1].item<double>());
    wall_s_ = counters[2].item<double>();
    lr_ = counters[3].item<double>();
    for (auto& group : optimizer_->param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr_);
    if (rank() == 0) {
      // rank 0's own envs, rng and episodes (a rank > 0 reads its own: load_rank_state)
      gen_.set_state(g);
      env_.load_state(tensor_bytes(env_state));
      metrics_.restore(tensor_bytes(metrics), out_ / "metrics.csv");
      read_episodes(ar, episodes_, env_.num_envs(), env_.resumes_episodes());
    }
  } catch (const c10::Error& e) {
    throw Error(origin + ": corrupted or incompatible checkpoint (" + std::string(e.what_without_backtrace()) + ")");
  }
}

void PpoTrainer::save_rank_state(const fs::path& path) const {
  torch::serialize::OutputArchive ar;
  ar.write("generator", gen_.get_state());
  ar.write("counters", torch::tensor({static_cast<double>(iteration_)}, torch::kFloat64));
  ar.write("world_size", torch::tensor({world_size_of(group_)}, torch::kInt64));
  ar.write("env_state", bytes_tensor(env_.save_state()));
  write_episodes(ar, episodes_);
  fs::create_directories(path.parent_path());
  const fs::path tmp = temp_path_for(path);
  ar.save_to(tmp.string());
  commit_temp_file(tmp, path);
}

void PpoTrainer::load_rank_state(const fs::path& path) {
  if (!fs::exists(path)) {
    throw Error(fmt::format("{}{}: no such file: rank {}'s part of the checkpoint (its env, rng and episodes) is "
                            "written there by that rank",
                            rank_prefix(group_), path.string(), rank()));
  }
  torch::serialize::InputArchive ar;
  try {
    ar.load_from(path.string());
    require_world_size(ar, group_, path.string());
    torch::Tensor g, counters, env_state;
    ar.read("generator", g);
    ar.read("counters", counters);
    ar.read("env_state", env_state);
    if (static_cast<int>(counters[0].item<double>()) != iteration_) {
      throw Error(fmt::format("{}: rank {}'s state is of iteration {}, the checkpoint of iteration {}", path.string(),
                              rank(), static_cast<int>(counters[0].item<double>()), iteration_));
    }
    gen_.set_state(g);
    env_.load_state(tensor_bytes(env_state));
    read_episodes(ar, episodes_, env_.num_envs(), env_.resumes_episodes());
  } catch (const c10::Error& e) {
    throw Error(path.string() + ": corrupted or incompatible rank state (" + std::string(e.what_without_backtrace()) +
                ")");
  }
}

torch::Tensor PpoTrainer::act_deterministic(const torch::Tensor& obs) {
  torch::NoGradGuard guard;
  return policy_->action_mean(config_.ppo.normalize_obs ? obs_norm_->forward(obs) : obs);
}

void PpoTrainer::resume() {
  const fs::path path = out_ / "checkpoint.pt";
  if (group_ == nullptr) return load_checkpoint(path);
  // rank 0's checkpoint is every rank's (ranks on other machines have no copy of it), then each
  // rank > 0 its own part
  std::string bytes;
  if (rank() == 0) {
    if (!fs::exists(path)) throw Error(path.string() + ": no such checkpoint");
    bytes = read_file(path);
    group_->publish("hipan/resume/checkpoint", bytes);
  } else {
    bytes = group_->fetch("hipan/resume/checkpoint");
  }
  torch::serialize::InputArchive ar;
  try {
    ar.load_from(bytes.data(), bytes.size());
  } catch (const c10::Error& e) {
    throw Error(path.string() + ": corrupted or incompatible checkpoint (" + std::string(e.what_without_backtrace()) +
                ")");
  }
  load_archive(ar, path.string());
  if (rank() != 0) load_rank_state(rank_checkpoint_path(out_, group_));
  check_replicas_agree(group_, policy_->parameters());
}

void PpoTrainer::export_policy(const fs::path& path) const {
  SafetensorsFile f;
  const int k = append_mlp(f, "actor", policy_->actor);
  const bool spatial = policy_->has_spatial();
  const int ke = policy_->has_encoder() && !spatial ? append_mlp(f, "encoder", policy_->encoder) : 0;
  if (spatial) append_spatial(f, "spatial", policy_->spatial);
  append_tensor(f, "actor.log_std", policy_->action_std().log().detach());  // the std it acts with (its ceiling applied)
  append_tensor(f, "obs_norm.mean", obs_norm_->mean);
  append_tensor(f, "obs_norm.var", obs_norm_->var);
  nlohmann::json layout = nlohmann::json::array();
  for (const auto& s : env_.obs_layout().slices) layout.push_back({{"name", s.name}, {"offset", s.offset}, {"size", s.size}});
  f.metadata["format"] = "hipan-policy/1";
  f.metadata["task"] = config_.task;
  nlohmann::json arch = nlohmann::json({{"type", "mlp_gaussian"},
                                               {"activation", "elu"},
                                               {"obs_dim", env_.obs_layout().size()},
                                               {"action_dim", env_.action_dim()},
                                               {"hidden", config_.ppo.network.actor_hidden},
                                               {"layers", k},
                                               {"encoder", {{"offset", policy_->encoded.offset},
                                                            {"size", policy_->encoded.size},
                                                            {"layers", ke},
                                                            {"latent", policy_->has_encoder() && !spatial
                                                                           ? config_.ppo.network.latent
                                                                           : 0}}}});
  if (spatial) {
    const SpatialEncoderConfig& sc = config_.ppo.network.spatial;
    auto conv = [](const ConvEncoderConfig& c) {
      return nlohmann::json({{"channels", c.channels}, {"kernels", c.kernels}, {"strides", c.strides},
                             {"features", c.latent}});
    };
    arch["spatial"] = {{"offset", policy_->encoded.offset}, {"size", policy_->encoded.size},
                       {"shape3d", sc.shape3d},         {"shape2d", sc.shape2d},
                       {"map3d", conv(sc.map3d)},       {"map25d", conv(sc.map25d)},
                       {"map3d_encoding", "height_channels"}, {"channels2d", sc.channels2d()},
                       {"latent", sc.latent}};
  }
  f.metadata["architecture"] = arch.dump();
  f.metadata["obs_layout"] = nlohmann::json({{"name", env_.obs_layout().name}, {"slices", layout}}).dump();
  f.metadata["normalizer"] = nlohmann::json({{"enabled", config_.ppo.normalize_obs},
                                             {"eps", obs_norm_->eps},
                                             {"count", obs_norm_->count.item<double>()}})
                                 .dump();
  f.metadata["command_ranges"] = "{}";
  for (const auto& [k, v] : env_.metadata()) f.metadata[k] = v;
  f.metadata["config"] = config_.source_yaml;
  f.metadata["iteration"] = std::to_string(iteration_);
  f.metadata["samples"] = std::to_string(samples_);
  save_safetensors(f, path);
}

}  // namespace hipan
