#include "hipan/rl/student.h"

#include <ATen/CPUGeneratorImpl.h>
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/core/progress.h"
#include "hipan/rl/blas_check.h"
#include "hipan/rl/data_parallel.h"
#include "hipan/rl/ppo.h"
#include "hipan/rl/trainer.h"

namespace hipan {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

torch::Tensor vector_tensor(const std::vector<float>& v) {
  return torch::from_blob(const_cast<float*>(v.data()), {static_cast<int64_t>(v.size())}, torch::kFloat32).clone();
}

// an mlp rebuilt from a file's prefix.k.weight / prefix.k.bias chain
Mlp mlp_from_file(const SafetensorsFile& f, const std::string& prefix, std::vector<int>* hidden_out = nullptr) {
  std::vector<const NamedTensor*> ws, bs;
  for (int k = 0; f.has(prefix + "." + std::to_string(k) + ".weight"); ++k) {
    ws.push_back(&f.at(prefix + "." + std::to_string(k) + ".weight"));
    bs.push_back(&f.at(prefix + "." + std::to_string(k) + ".bias"));
  }
  if (ws.empty()) throw Error("the teacher file has no '" + prefix + "' layers");
  std::vector<int> hidden;
  for (size_t k = 0; k + 1 < ws.size(); ++k) hidden.push_back(static_cast<int>(ws[k]->shape[0]));
  Mlp m(static_cast<int>(ws.front()->shape[1]), hidden, static_cast<int>(ws.back()->shape[0]));
  torch::NoGradGuard guard;
  int k = 0;
  for (auto& child : m->layers->children()) {
    if (auto* lin = child->as<torch::nn::Linear>()) {
      lin->weight.copy_(vector_tensor(ws[k]->data).reshape(lin->weight.sizes()));
      lin->bias.copy_(vector_tensor(bs[k]->data));
      ++k;
    }
  }
  if (hidden_out) *hidden_out = hidden;
  return m;
}

// the mean over a batch of the squared error summed over the last dimension
torch::Tensor sum_mse(const torch::Tensor& a, const torch::Tensor& b) { return (a - b).pow(2).sum(-1).mean(); }

}  // namespace

torch::Tensor unexplained_share(const torch::Tensor& a, const torch::Tensor& b, const torch::Tensor& var) {
  return ((a - b).pow(2) / var).mean();
}

TorchTeacher TorchTeacher::from_file(const PolicyFile& p) {
  TorchTeacher t;
  const SafetensorsFile& f = p.file();
  const json arch = json::parse(p.metadata("architecture", "{}"));
  const json enc = arch.value("encoder", json::object());
  if (enc.value("size", 0) <= 0) throw Error("dagger: the teacher must have a domain encoder (architecture.encoder)");
  t.layout = p.layout();
  t.proprioception = t.layout.at("proprioception");
  t.command = t.layout.at("command");
  t.motion = t.layout.at("motion");
  t.enc_offset = enc.value("offset", 0);
  t.enc_size = enc.value("size", 0);
  t.latent = enc.value("latent", 0);
  // the backbone reads [proprioception, command, motion, z]: the student's estimators replace z and motion
  if (t.proprioception.offset != 0 || t.command.offset != t.proprioception.size ||
      t.motion.offset != t.command.offset + t.command.size || t.enc_offset != t.motion.offset + t.motion.size ||
      t.enc_offset + t.enc_size != p.obs_dim()) {
    throw Error("dagger: the teacher's layout must be [proprioception, command, motion, encoded slices...]");
  }
  t.mean = vector_tensor(f.at("obs_norm.mean").data);
  t.var = vector_tensor(f.at("obs_norm.var").data);
  t.eps = json::parse(p.metadata("normalizer", "{}")).value("eps", 1e-2);
  if (!json::parse(p.metadata("normalizer", "{}")).value("enabled", true)) {
    t.mean.zero_();
    t.var.fill_(std::pow(1.0 - t.eps, 2));  // (x - 0) / (sqrt(var) + eps) = x
  }
  t.encoder = mlp_from_file(f, "encoder");
  t.actor = mlp_from_file(f, "actor", &t.actor_hidden);
  t.encoder->eval();
  t.actor->eval();
  return t;
}

TorchTeacher::Labels TorchTeacher::label(const torch::Tensor& state) {
  torch::NoGradGuard guard;
  const auto n = normalize(state);
  Labels l;
  l.latent = encoder->forward(n.slice(1, enc_offset, enc_offset + enc_size));
  l.motion = n.slice(1, motion.offset, motion.offset + motion.size);
  l.action = actor->forward(torch::cat({n.slice(1, 0, enc_offset), l.latent}, 1));
  return l;
}

HistoryStudentImpl::HistoryStudentImpl(int frame_dim, int history_len, int command_dim, int motion_dim, int latent_dim,
                                       const std::vector<int>& backbone_hidden, int action_dim,
                                       const StudentNetworkConfig& c)
    : frame(frame_dim), history(history_len), command(command_dim), motion_history(c.motion_history) {
  if (history < 1 || motion_history < 1 || motion_history > history) {
    throw Error(fmt::format("student: motion_history must lie in [1, {}] (the history's frames)", history));
  }
  domain = register_module("domain", Mlp(history * frame, c.domain_hidden, latent_dim));
  motion = register_module("motion", Mlp(motion_history * frame, c.motion_hidden, motion_dim));
  backbone = register_module("backbone", Mlp(frame + command + motion_dim + latent_dim, backbone_hidden, action_dim));
}

HistoryStudentImpl::Output HistoryStudentImpl::forward(const torch::Tensor& obs) {
  Output o;
  o.latent = domain->forward(obs.slice(1, 0, history * frame));
  o.motion = motion->forward(obs.slice(1, 0, motion_history * frame));
  const auto c = obs.slice(1, history * frame, history * frame + command);
  o.action = backbone->forward(torch::cat({obs.slice(1, 0, frame), c, o.motion, o.latent}, 1));
  return o;
}

void DaggerSettings::read_dagger_settings(const ConfigReader& d) {
  teacher = d.require_string("teacher");
  steps_per_env = static_cast<int>(d.get_int("steps_per_env", steps_per_env));
  if (steps_per_env < 1) d.fail("steps_per_env", "a positive number of steps per iteration");
  beta_start = d.get_nonnegative("beta_start", beta_start);
  if (beta_start > 1) d.fail("beta_start", "a probability in [0, 1]");
  beta_decay = d.get_nonnegative("beta_decay", beta_decay);
  if (beta_decay > 1) d.fail("beta_decay", "a factor in [0, 1]");
  learning_rate = d.get_positive("learning_rate", learning_rate);
  max_grad_norm = d.get_positive("max_grad_norm", max_grad_norm);
  latent_weight = d.get_nonnegative("latent_weight", latent_weight);
}

StudentTrainConfig StudentTrainConfig::from_config(const ConfigReader& c) {
  StudentTrainConfig t;
  t.read_run_settings(c);
  const ConfigReader d = c.child("dagger");
  t.read_dagger_settings(d);
  t.dataset_size = d.get_int("dataset_size", t.dataset_size);
  t.updates_per_iteration = static_cast<int>(d.get_int("updates_per_iteration", t.updates_per_iteration));
  t.minibatch = static_cast<int>(d.get_int("minibatch", t.minibatch));
  if (t.dataset_size < 1 || t.updates_per_iteration < 0 || t.minibatch < 1) {
    d.fail("dataset_size", "positive dataset_size and minibatch, and updates_per_iteration >= 0");
  }
  t.motion_weight = d.get_nonnegative("motion_weight", t.motion_weight);
  t.loss_scale = d.get_string("loss_scale", t.loss_scale);
  if (t.loss_scale != "raw" && t.loss_scale != "variance") d.fail("loss_scale", "raw or variance");
  const ConfigReader n = d.child("network");
  t.network.motion_history = static_cast<int>(n.get_int("motion_history", t.network.motion_history));
  t.network.domain_hidden = layer_sizes(n, "domain_hidden", t.network.domain_hidden);
  t.network.motion_hidden = layer_sizes(n, "motion_hidden", t.network.motion_hidden);
  t.motion_channels = d.get_strings("motion_channels", {});
  return t;
}

namespace {
// the teacher, once its file is read and checked against the env: its actions are residuals on its
// gait prior when it had one, so the env must apply the same
TorchTeacher teacher_for(const VecEnv& env, const fs::path& file) {
  const PolicyFile tf = PolicyFile::load(file);
  const auto em = env.metadata();
  const std::string want = tf.metadata("gait", "{}");
  const std::string have = em.count("gait") ? em.at("gait") : "{}";
  if (want != have) {
    throw Error(fmt::format("dagger: the env's gait prior {} is not the teacher's {} (set env.gait.from: {})", have,
                            want, file.string()));
  }
  return TorchTeacher::from_file(tf);
}
}  // namespace

StudentTrainer::StudentTrainer(VecEnv& env, const StudentTrainConfig& config, fs::path out_dir, ProcessGroup* group)
    : env_(env),
      config_(config),
      out_(std::move(out_dir)),
      group_(group),
      gen_(at::make_generator<at::CPUGeneratorImpl>(config.seed + rank_of(group))),
      teacher_(teacher_for(env, config.teacher)),
      episodes_(env.num_envs()),
      metrics_("iteration,samples,wall_s,mean_return,loss_action,loss_latent,loss_motion,samples_per_s,collect_s,fit_s") {
  warn_if_reference_blas();
  keep_freed_memory();
  torch::set_num_threads(config.torch_threads);
  limit_blas_threads(config.torch_threads);
  if (!(env.critic_layout() == teacher_.layout)) {
    throw Error(fmt::format("dagger: the env's teacher state '{}' ({} values) is not the teacher's layout '{}' ({})",
                            env.critic_layout().name, env.critic_layout().size(), teacher_.layout.name,
                            teacher_.layout.size()));
  }
  const ObsLayout& sl = env.obs_layout();
  const ObsSlice& hist = sl.at("proprioception_history");
  const ObsSlice& cmd = sl.at("command");
  const int frame = teacher_.proprioception.size;
  if (hist.offset != 0 || hist.size % frame != 0 || cmd.offset != hist.size || cmd.size != teacher_.command.size) {
    throw Error(fmt::format("dagger: the student layout '{}' must be [proprioception_history (H x {}), command ({})]",
                            sl.name, frame, teacher_.command.size));
  }
  const int H = hist.size / frame;
  student_ = HistoryStudent(frame, H, cmd.size, teacher_.motion.size, teacher_.latent, teacher_.actor_hidden,
                            env.action_dim(), config.network);
  init_linear_layers(*student_, gen_);
  {
    // the backbone starts as the teacher's
    torch::NoGradGuard guard;
    auto dst = student_->backbone->parameters(), src = teacher_.actor->parameters();
    for (size_t k = 0; k < dst.size(); ++k) dst[k].copy_(src[k]);
  }
  const auto sd = teacher_.var.sqrt() + teacher_.eps;
  auto slice = [](const torch::Tensor& t, const ObsSlice& s) { return t.slice(0, s.offset, s.offset + s.size); };
  mean_ = torch::cat({slice(teacher_.mean, teacher_.proprioception).repeat({H}), slice(teacher_.mean, teacher_.command)});
  std_ = torch::cat({slice(sd, teacher_.proprioception).repeat({H}), slice(sd, teacher_.command)});
  optimizer_ = std::make_unique<torch::optim::Adam>(student_->parameters(),
                                                    torch::optim::AdamOptions(config.learning_rate));
  const int64_t D = config.dataset_size;
  if (D < env.num_envs()) throw Error("dagger.dataset_size must hold at least one step of every env");
  d_obs_ = torch::zeros({D, sl.size()});
  d_action_ = torch::zeros({D, env.action_dim()});
  d_latent_ = torch::zeros({D, teacher_.latent});
  d_motion_ = torch::zeros({D, teacher_.motion.size});
  broadcast_tensors(group_, student_->parameters());  // every replica starts as rank 0's
}

std::vector<bool> StudentTrainer::agree(const std::vector<bool>& flags) { return any_rank(group_, flags); }

double StudentTrainer::recent_return() const { return episodes_.mean_return(); }

void StudentTrainer::collect() {
  const int N = env_.num_envs();
  const int od = env_.obs_layout().size(), cd = env_.critic_layout().size();
  const double beta = config_.beta_start * std::pow(config_.beta_decay, iteration_);
  std::vector<float> obs(static_cast<size_t>(N) * od), crit(static_cast<size_t>(N) * cd);
  StepResult res;
  double teacher_share = 0;
  torch::NoGradGuard guard;
  for (int t = 0; t < config_.steps_per_env; ++t) {
    env_.observe(obs.data(), crit.data());
    const auto o = normalize(torch::from_blob(obs.data(), {N, od}, torch::kFloat32));
    const auto labels = teacher_.label(torch::from_blob(crit.data(), {N, cd}, torch::kFloat32));
    const auto mine = student_->forward(o).action;
    const auto use_teacher = torch::bernoulli(torch::full({N, 1}, beta), gen_);
    teacher_share += use_teacher.mean().item<double>();
    const auto act = (use_teacher * labels.action + (1 - use_teacher) * mine).contiguous();
    // into the ring
    const auto rows = (torch::arange(N, torch::kLong) + d_next_) % config_.dataset_size;
    d_obs_.index_copy_(0, rows, o);
    d_action_.index_copy_(0, rows, labels.action);
    d_latent_.index_copy_(0, rows, labels.latent);
    d_motion_.index_copy_(0, rows, labels.motion);
    d_next_ = (d_next_ + N) % config_.dataset_size;
    d_count_ = std::min<int64_t>(config_.dataset_size, d_count_ + N);
    env_.step(act.data_ptr<float>(), res);
    episodes_.record(res);
    for (const auto& [k, v] : res.extras) extras_[k] = v;
  }
  samples_ += static_cast<int64_t>(config_.steps_per_env) * N * world_size_of(group_);  // every rank's
  extras_["beta"] = beta;
  extras_["teacher_share"] = teacher_share / config_.steps_per_env;
}

void StudentTrainer::fit() {
  if (d_count_ == 0) return;
  std::array<double, 3> sums{};
  torch::Tensor motion_sq;
  const bool scaled = config_.loss_scale == "variance";
  torch::Tensor var_a, var_z, var_m;  // per channel, over the dataset (a floor keeps a constant channel finite)
  if (scaled) {
    auto variance = [&](const torch::Tensor& d) { return d.slice(0, 0, d_count_).var(0).clamp_min(1e-6); };
    var_a = variance(d_action_), var_z = variance(d_latent_), var_m = variance(d_motion_);
  }
  auto term = [&](const torch::Tensor& out, const torch::Tensor& label, const torch::Tensor& var) {
    return scaled ? unexplained_share(out, label, var) : sum_mse(out, label);
  };
  for (int u = 0; u < config_.updates_per_iteration; ++u) {
    const auto idx = torch::randint(d_count_, {std::min<int64_t>(config_.minibatch, d_count_)}, gen_);
    const auto out = student_->forward(d_obs_.index_select(0, idx));
    const auto la = term(out.action, d_action_.index_select(0, idx), var_a);
    const auto lz = term(out.latent, d_latent_.index_select(0, idx), var_z);
    const auto mot = d_motion_.index_select(0, idx);
    const auto lm = term(out.motion, mot, var_m);
    const auto loss = la + config_.latent_weight * lz + config_.motion_weight * lm;
    optimizer_->zero_grad();
    loss.backward();
    double unused = 0;
    average_gradients(group_, student_->parameters(), true, unused);  // the ranks' mean (issue #47)
    torch::nn::utils::clip_grad_norm_(student_->parameters(), config_.max_grad_norm);
    optimizer_->step();
    sums[0] += la.item<double>(), sums[1] += lz.item<double>(), sums[2] += lm.item<double>();
    motion_sq = (out.motion.detach() - mot).pow(2).mean(0);
  }
  for (int k = 0; k < 3; ++k) losses_[k] = sums[k] / std::max(1, config_.updates_per_iteration);
  if (motion_sq.defined()) {
    // the motion estimate's rmse per channel in x_m's units (the teacher's normalisation undone)
    const ObsSlice& m = teacher_.motion;
    const auto sd = (teacher_.var.slice(0, m.offset, m.offset + m.size).sqrt() + teacher_.eps);
    const auto rmse = motion_sq.sqrt() * sd;
    const auto& names = config_.motion_channels;
    for (int k = 0; k < m.size; ++k) {
      const std::string name = static_cast<int>(names.size()) == m.size ? names[k] : std::to_string(k);
      extras_["motion_rmse/" + name] = rmse[k].item<double>();
    }
  }
}

void StudentTrainer::write_logs() const {
  if (rank() == 0) metrics_.write(out_ / "metrics.csv");
}

void StudentTrainer::train(bool progress) { run_training(*this, config_, "dagger " + config_.task, out_, progress); }

std::string StudentTrainer::close_iteration(const IterationTime& time) {
  wall_s_ += time.total();
  ++iteration_;
  const double rate =
      static_cast<double>(config_.steps_per_env) * env_.num_envs() * world_size_of(group_) / time.total();
  const std::string row = fmt::format("{},{},{:.3f},{:.4f},{:.6g},{:.6g},{:.6g},{:.1f},{:.3f},{:.3f}", iteration_,
                                      samples_, wall_s_, recent_return(), losses_[0], losses_[1], losses_[2], rate,
                                      time.collect_s, time.learn_s);
  metrics_.add(row, extras_);
  write_logs();
  return fmt::format("return {:.1f}, loss a {:.3f} z {:.3f} m {:.3f}, beta {:.2f}, {:.0f} samples/s", recent_return(),
                     losses_[0], losses_[1], losses_[2], extras_["beta"], rate);
}

void StudentTrainer::save() {
  check_replicas_agree(group_, student_->parameters());
  const fs::path path = rank_checkpoint_path(out_, group_);
  fs::create_directories(path.parent_path());
  save_checkpoint(path);
  if (rank() != 0) return;
  export_policy(out_ / "student.safetensors", out_ / "motion_estimator.safetensors");
}

std::string StudentTrainer::summary() const { return fmt::format("return {:.1f}", recent_return()); }

void save_distillation_checkpoint(const fs::path& path, const torch::nn::Module& model,
                                  const torch::optim::Optimizer& optimizer, const torch::Generator& gen,
                                  const DistillationCheckpoint& parts) {
  torch::serialize::OutputArchive ar, m, opt;
  model.save(m);
  optimizer.save(opt);
  ar.write("model", m);
  ar.write("optimizer", opt);
  ar.write("generator", gen.get_state());
  ar.write("counters", torch::tensor(parts.counters, torch::kFloat64));
  ar.write("env_state", bytes_tensor(parts.env_state));
  ar.write("metrics", bytes_tensor(parts.metrics));
  ar.write("world_size", torch::tensor({static_cast<int64_t>(parts.world_size)}, torch::kInt64));
  for (const auto& [name, t] : parts.extra) ar.write(name, t);
  const fs::path tmp = temp_path_for(path);
  ar.save_to(tmp.string());
  commit_temp_file(tmp, path);
}

DistillationCheckpoint load_distillation_checkpoint(const fs::path& path, torch::nn::Module& model,
                                                    torch::optim::Optimizer& optimizer, torch::Generator& gen,
                                                    const std::vector<std::string>& extra_names) {
  if (!fs::exists(path)) throw Error(path.string() + ": no such checkpoint");
  torch::serialize::InputArchive ar, m, opt;
  DistillationCheckpoint parts;
  try {
    ar.load_from(path.string());
    ar.read("model", m);
    ar.read("optimizer", opt);
    model.load(m);
    optimizer.load(opt);
    torch::Tensor g, counters, env_state, metrics;
    ar.read("generator", g);
    ar.read("counters", counters);
    ar.read("env_state", env_state);
    ar.read("metrics", metrics);
    gen.set_state(g);
    const auto c = counters.contiguous();
    parts.counters.assign(c.data_ptr<double>(), c.data_ptr<double>() + c.numel());
    parts.env_state = tensor_bytes(env_state);
    parts.metrics = tensor_bytes(metrics);
    torch::Tensor w;
    parts.world_size = ar.try_read("world_size", w) ? static_cast<int>(w.item<int64_t>()) : 1;
    for (const std::string& name : extra_names) {
      torch::Tensor t;
      ar.read(name, t);
      parts.extra[name] = t;
    }
  } catch (const c10::Error& e) {
    throw Error(path.string() + ": corrupted or incompatible checkpoint (" + std::string(e.what_without_backtrace()) +
                ")");
  }
  return parts;
}

void StudentTrainer::save_checkpoint(const fs::path& path) const {
  std::vector<float> returns;  // the student's checkpoint keeps the finished returns only
  for (const auto& [r, l] : episodes_.finished()) returns.push_back(r);
  save_distillation_checkpoint(path, *student_, *optimizer_, gen_,
                               {{static_cast<double>(iteration_), static_cast<double>(samples_), wall_s_},
                                env_.save_state(),
                                metrics_.serialize(),
                                {{"finished", torch::tensor(returns, torch::kFloat32)}},
                                world_size_of(group_)});
}

void StudentTrainer::load_checkpoint(const fs::path& path) {
  const DistillationCheckpoint c = load_distillation_checkpoint(path, *student_, *optimizer_, gen_, {"finished"});
  require_world_size(c.world_size, group_, path.string());
  if (c.counters.size() < 3) throw Error(path.string() + ": a checkpoint without the student's counters");
  iteration_ = static_cast<int>(c.counters[0]);
  samples_ = static_cast<int64_t>(c.counters[1]);
  wall_s_ = c.counters[2];
  env_.load_state(c.env_state);
  if (rank() == 0) metrics_.restore(c.metrics, out_ / "metrics.csv");
  const auto f = c.extra.at("finished").contiguous();
  episodes_.restore(std::vector<float>(f.data_ptr<float>(), f.data_ptr<float>() + f.numel()), {});
  // the dataset is not checkpointed (a gigabyte): it refills from the resumed student's roll-outs
}

void StudentTrainer::resume() {
  load_checkpoint(rank_checkpoint_path(out_, group_));  // each rank its own whole checkpoint
  check_replicas_agree(group_, student_->parameters());
}

void StudentTrainer::export_policy(const fs::path& student_path, const fs::path& motion_path) const {
  const PolicyFile teacher = PolicyFile::load(config_.teacher);
  const ObsLayout& sl = env_.obs_layout();
  const int F = student_->frame, H = student_->history, M = student_->motion_history;
  const auto var = (std_ - teacher_.eps).pow(2);  // (x - mean) / (sqrt(var) + eps) = (x - mean) / std_
  auto layout_json = [](const ObsLayout& l) {
    json slices = json::array();
    for (const auto& s : l.slices) slices.push_back({{"name", s.name}, {"offset", s.offset}, {"size", s.size}});
    return json({{"name", l.name}, {"slices", slices}}).dump();
  };
  auto common = [&](SafetensorsFile& f, const std::string& task) {
    f.metadata["format"] = "hipan-policy/1";
    f.metadata["task"] = task;
    f.metadata["normalizer"] = json({{"enabled", true}, {"eps", teacher_.eps}}).dump();
    f.metadata["config"] = config_.source_yaml;
    f.metadata["iteration"] = std::to_string(iteration_);
    f.metadata["samples"] = std::to_string(samples_);
    f.metadata["teacher"] = config_.teacher.string();
    f.metadata["command_ranges"] = teacher.metadata("command_ranges", "{}");
    f.metadata["gait"] = teacher.metadata("gait", "{}");  // the teacher's gait prior is the student's too
  };
  {
    SafetensorsFile f;
    const int la = append_mlp(f, "actor", student_->backbone);
    const int ld = append_mlp(f, "estimator.domain", student_->domain);
    const int lm = append_mlp(f, "estimator.motion", student_->motion);
    append_tensor(f, "obs_norm.mean", mean_);
    append_tensor(f, "obs_norm.var", var);
    common(f, config_.task);
    const ObsSlice& cmd = sl.at("command");
    f.metadata["architecture"] =
        json({{"type", "mlp_gaussian"},
              {"activation", "elu"},
              {"obs_dim", sl.size()},
              {"action_dim", env_.action_dim()},
              {"hidden", teacher_.actor_hidden},
              {"layers", la},
              {"estimators", json::array({{{"name", "motion"}, {"offset", 0}, {"size", M * F}, {"layers", lm},
                                           {"out", teacher_.motion.size}},
                                          {{"name", "domain"}, {"offset", 0}, {"size", H * F}, {"layers", ld},
                                           {"out", teacher_.latent}}})},
              {"backbone_inputs", json::array({{{"offset", 0}, {"size", F}},
                                               {{"offset", cmd.offset}, {"size", cmd.size}},
                                               {{"estimator", "motion"}},
                                               {{"estimator", "domain"}}})},
              {"latent", "domain"}})
            .dump();
    f.metadata["obs_layout"] = layout_json(sl);
    f.metadata["motion_units"] = "normalised with the teacher's x_m statistics (motion_estimator.safetensors is in m/s, m, rad)";
    save_safetensors(f, student_path);
  }
  {
    // the motion estimator alone, its last layer scaled back to x_m's units
    SafetensorsFile f;
    const int lm = append_mlp(f, "actor", student_->motion);
    const ObsSlice& m = teacher_.motion;
    const auto scale = teacher_.var.slice(0, m.offset, m.offset + m.size).sqrt() + teacher_.eps;
    const auto shift = teacher_.mean.slice(0, m.offset, m.offset + m.size);
    for (auto& t : f.tensors) {
      if (t.name == fmt::format("actor.{}.weight", lm - 1)) {
        const int in = static_cast<int>(t.shape[1]);
        for (int o = 0; o < m.size; ++o) {
          for (int i = 0; i < in; ++i) t.data[static_cast<size_t>(o) * in + i] *= scale[o].item<float>();
        }
      } else if (t.name == fmt::format("actor.{}.bias", lm - 1)) {
        for (int o = 0; o < m.size; ++o) t.data[o] = t.data[o] * scale[o].item<float>() + shift[o].item<float>();
      }
    }
    append_tensor(f, "obs_norm.mean", mean_.slice(0, 0, M * F));
    append_tensor(f, "obs_norm.var", var.slice(0, 0, M * F));
    common(f, "motion_estimator");
    const ObsLayout ml = ObsLayout::sequential("proprioception_history", {{"proprioception_history", M * F}});
    f.metadata["architecture"] = json({{"type", "mlp_gaussian"},
                                       {"activation", "elu"},
                                       {"obs_dim", M * F},
                                       {"action_dim", m.size},
                                       {"hidden", config_.network.motion_hidden},
                                       {"layers", lm}})
                                     .dump();
    f.metadata["obs_layout"] = layout_json(ml);
    f.metadata["outputs"] = "the teacher's motion slice x_m, in its units";
    save_safetensors(f, motion_path);
  }
}

}  // namespace hipan
