#include "hipan/rl/nav_student.h"

#include <ATen/CPUGeneratorImpl.h>
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/core/parallel.h"
#include "hipan/rl/blas_check.h"
#include "hipan/rl/data_parallel.h"
#include "hipan/rl/ppo.h"
#include "hipan/rl/student.h"

namespace hipan {

namespace fs = std::filesystem;
using nlohmann::json;

NavStudentImpl::NavStudentImpl(int h, int w, int rest_dim, int latent, const std::vector<int>& backbone_hidden,
                               int action_dim, const NavStudentNetworkConfig& c)
    : depth_height(h), depth_width(w), rest(rest_dim), memory_dim(c.memory) {
  cnn = register_module("cnn", ConvEncoder2d(1, h, w, c.cnn));
  gru = register_module("gru", torch::nn::GRU(torch::nn::GRUOptions(c.cnn.latent + rest_dim, c.memory)));
  head = register_module("head", torch::nn::Linear(c.memory, latent));
  backbone = register_module("backbone", Mlp(rest_dim + latent, backbone_hidden, action_dim));
}

NavStudentImpl::Output NavStudentImpl::forward(const torch::Tensor& obs, torch::Tensor& memory,
                                               const torch::Tensor& dones) {
  const int64_t T = obs.size(0), N = obs.size(1), pixels = static_cast<int64_t>(depth_height) * depth_width;
  // every frame of the sequence through the cnn at once; the gru then step by step (a done clears
  // the memory before the next step)
  const auto depth = obs.slice(2, 0, pixels).reshape({T * N, 1, depth_height, depth_width});
  const auto features = torch::elu(cnn->forward(depth)).view({T, N, -1});
  const auto others = obs.slice(2, pixels, pixels + rest);
  const auto x = torch::cat({features, others}, 2);
  std::vector<torch::Tensor> zs;
  zs.reserve(T);
  for (int64_t t = 0; t < T; ++t) {
    auto [y, h] = gru->forward(x[t].unsqueeze(0), memory);
    zs.push_back(head->forward(y[0]));
    memory = h * (1.0 - dones[t]).view({1, -1, 1});
  }
  Output o;
  o.latent = torch::stack(zs);
  o.action = backbone->forward(torch::cat({others, o.latent}, 2));
  return o;
}

SafetensorsFile nav_student_file(const NavStudent& s, const ObsLayout& layout, const torch::Tensor& mean,
                                 const torch::Tensor& var, double eps, const std::map<std::string, std::string>& metadata) {
  SafetensorsFile f;
  append_conv_encoder(f, "perception.cnn", s->cnn);
  auto params = s->gru->named_parameters();
  append_tensor(f, "perception.gru.weight_ih", params["weight_ih_l0"]);
  append_tensor(f, "perception.gru.weight_hh", params["weight_hh_l0"]);
  append_tensor(f, "perception.gru.bias_ih", params["bias_ih_l0"]);
  append_tensor(f, "perception.gru.bias_hh", params["bias_hh_l0"]);
  append_tensor(f, "perception.head.weight", s->head->weight);
  append_tensor(f, "perception.head.bias", s->head->bias);
  const int layers = append_mlp(f, "actor", s->backbone);
  append_tensor(f, "obs_norm.mean", mean);
  append_tensor(f, "obs_norm.var", var);
  for (const auto& [k, v] : metadata) f.metadata[k] = v;
  std::vector<int> strides;
  for (auto& m : s->cnn->convs->children()) {
    if (auto* c = m->as<torch::nn::Conv2d>()) strides.push_back(static_cast<int>(c->options.stride()->at(0)));
  }
  const int pixels = s->depth_height * s->depth_width;
  const json rest = {{"offset", pixels}, {"size", s->rest}};
  f.metadata["format"] = "hipan-policy/1";
  f.metadata["architecture"] =
      json({{"type", "mlp_gaussian"},
            {"activation", "elu"},
            {"obs_dim", layout.size()},
            {"action_dim", s->backbone->out_dim},
            {"layers", layers},
            {"recurrent",
             {{"name", "perception"},
              {"depth", {{"offset", 0}, {"height", s->depth_height}, {"width", s->depth_width}, {"strides", strides}}},
              {"inputs", json::array({rest})},
              {"memory", s->memory_dim}}},
            {"backbone_inputs", json::array({rest, {{"estimator", "perception"}}})},
            {"latent", "perception"}})
          .dump();
  json slices = json::array();
  for (const auto& sl : layout.slices) slices.push_back({{"name", sl.name}, {"offset", sl.offset}, {"size", sl.size}});
  f.metadata["obs_layout"] = json({{"name", layout.name}, {"slices", slices}}).dump();
  f.metadata["normalizer"] = json({{"enabled", true}, {"eps", eps}}).dump();
  return f;
}

void copy_actor_from_file(const PolicyFile& file, Mlp& mlp) {
  copy_mlp_from_file(file.file(), "actor", mlp, "the teacher's actor");
}

std::pair<torch::Tensor, torch::Tensor> student_normalizer_from_teacher(const PolicyFile& teacher,
                                                                        const ObsLayout& student) {
  const json norm = json::parse(teacher.metadata("normalizer", "{}"));
  const double eps = norm.value("eps", 1e-2);
  const NamedTensor& tm = teacher.file().at("obs_norm.mean");
  const NamedTensor& tv = teacher.file().at("obs_norm.var");
  auto mean = torch::zeros({student.size()});
  // (x - 0) / (sqrt(var) + eps) = x: the depth image enters as it is, in [0, 1]
  auto var = torch::full({student.size()}, static_cast<float>((1 - eps) * (1 - eps)));
  for (const ObsSlice& s : student.slices) {
    if (s.name == "depth") continue;
    const std::string name = s.name == "goal_body" ? "subgoal_body" : s.name;
    const ObsSlice& t = teacher.layout().at(name);
    if (t.size != s.size) {
      throw Error(fmt::format("the student's slice '{}' has {} values, the teacher's '{}' {}", s.name, s.size, name,
                              t.size));
    }
    for (int k = 0; k < s.size; ++k) {
      mean[s.offset + k] = tm.data[t.offset + k];
      var[s.offset + k] = tv.data[t.offset + k];
    }
  }
  return {mean, var};
}

NavStudentTrainConfig NavStudentTrainConfig::from_config(const ConfigReader& c) {
  NavStudentTrainConfig t;
  t.read_run_settings(c);
  const ConfigReader d = c.child("dagger");
  t.read_dagger_settings(d);
  t.dataset_chunks = static_cast<int>(d.get_int("dataset_chunks", t.dataset_chunks));
  t.updates_per_iteration = static_cast<int>(d.get_int("updates_per_iteration", t.updates_per_iteration));
  t.chunks_per_batch = static_cast<int>(d.get_int("chunks_per_batch", t.chunks_per_batch));
  t.backbone_lr_scale = d.get_nonnegative("backbone_lr_scale", t.backbone_lr_scale);
  if (t.dataset_chunks < 1) d.fail("dataset_chunks", "a positive chunk count");
  if (t.updates_per_iteration < 1) d.fail("updates_per_iteration", "a positive count");
  if (t.chunks_per_batch < 1) d.fail("chunks_per_batch", "a positive count");
  const ConfigReader n = d.child("network");
  if (n.has("cnn")) t.network.cnn = conv_encoder_config(n.child("cnn"), t.network.cnn);
  t.network.memory = static_cast<int>(n.get_int("memory", t.network.memory));
  if (t.network.memory < 1) n.fail("memory", "a positive gru state size");
  return t;
}

namespace {

// the teacher's exported file, checked against the env's privileged state
std::shared_ptr<const PolicyFile> nav_teacher_for(const VecEnv& env, const fs::path& file) {
  if (!fs::exists(file)) throw UsageError(fmt::format("dagger.teacher: {} does not exist", file.string()));
  auto t = std::make_shared<const PolicyFile>(PolicyFile::load(file));
  if (t->recurrent() || t->latent_dim() < 1) {
    throw UsageError(fmt::format("dagger.teacher: {} is not a high-level teacher (it has no spatial encoder)",
                                 file.string()));
  }
  if (!(env.critic_layout() == t->layout())) {
    throw Error(fmt::format("dagger: the env's teacher state '{}' ({} values) is not the teacher's layout '{}' ({})",
                            env.critic_layout().name, env.critic_layout().size(), t->layout().name,
                            t->layout().size()));
  }
  return t;
}

// the depth image's shape, from the env's metadata ({"height": h, "width": w})
std::array<int, 2> depth_shape_of(const VecEnv& env) {
  const auto md = env.metadata();
  const auto it = md.find("depth");
  if (it == md.end()) throw Error("dagger: the env renders no depth image (set env.student.enabled: true)");
  const json j = json::parse(it->second);
  return {j.value("height", 0), j.value("width", 0)};
}

// the hidden sizes of an exported actor chain (all but its last layer's outputs)
std::vector<int> actor_hidden_of(const PolicyFile& p) {
  std::vector<int> hidden;
  for (int k = 0; p.file().has(fmt::format("actor.{}.weight", k + 1)); ++k) {
    hidden.push_back(static_cast<int>(p.file().at(fmt::format("actor.{}.weight", k)).shape[0]));
  }
  return hidden;
}

}  // namespace

NavStudent initial_nav_student(const PolicyFile& teacher, int h, int w, int rest, int action_dim,
                               const NavStudentNetworkConfig& config, torch::Generator& gen) {
  NavStudent s(h, w, rest, teacher.latent_dim(), actor_hidden_of(teacher), action_dim, config);
  init_linear_layers(*s, gen);
  copy_actor_from_file(teacher, s->backbone);  // the backbone starts as the teacher's
  return s;
}

NavStudentTrainer::NavStudentTrainer(VecEnv& env, const NavStudentTrainConfig& config, fs::path out_dir,
                                     ProcessGroup* group)
    : env_(env),
      config_(config),
      out_(std::move(out_dir)),
      group_(group),
      gen_(at::make_generator<at::CPUGeneratorImpl>(config.seed + rank_of(group))),
      teacher_(nav_teacher_for(env, config.teacher)),
      metrics_(metrics_header()) {
  warn_if_reference_blas();
  keep_freed_memory();
  torch::set_num_threads(config.torch_threads);
  limit_blas_threads(config.torch_threads);
  const ObsLayout& sl = env.obs_layout();
  const auto [h, w] = depth_shape_of(env);
  const ObsSlice& depth = sl.at("depth");
  if (depth.offset != 0 || depth.size != h * w) {
    throw Error(fmt::format("dagger: the student layout '{}' must begin with the depth image ({} x {})", sl.name, h, w));
  }
  const int rest = sl.size() - depth.size;
  student_ = initial_nav_student(*teacher_, h, w, rest, env.action_dim(), config.network, gen_);
  std::tie(mean_, var_) = student_normalizer_from_teacher(*teacher_, sl);
  eps_ = json::parse(teacher_->metadata("normalizer", "{}")).value("eps", 1e-2);
  // two groups: the perception (cnn, gru, head) at the learning rate, the backbone at its scale
  std::vector<torch::Tensor> perception, backbone = student_->backbone->parameters();
  for (auto* m : {static_cast<torch::nn::Module*>(student_->cnn.get()), static_cast<torch::nn::Module*>(student_->gru.get()),
                  static_cast<torch::nn::Module*>(student_->head.get())}) {
    for (auto& p : m->parameters()) perception.push_back(p);
  }
  std::vector<torch::optim::OptimizerParamGroup> groups;
  groups.emplace_back(perception, std::make_unique<torch::optim::AdamOptions>(config.learning_rate));
  groups.emplace_back(backbone,
                      std::make_unique<torch::optim::AdamOptions>(config.learning_rate * config.backbone_lr_scale));
  optimizer_ = std::make_unique<torch::optim::Adam>(std::move(groups), torch::optim::AdamOptions(config.learning_rate));
  memory_ = student_->initial_memory(env.num_envs());
  broadcast_tensors(group_, student_->parameters());  // every replica starts as rank 0's
}

std::vector<bool> NavStudentTrainer::agree(const std::vector<bool>& flags) { return any_rank(group_, flags); }

std::string NavStudentTrainer::metrics_header() const {
  return "iteration,samples,wall_s,success_rate,loss_command,loss_latent,beta,samples_per_s,collect_s,fit_s";
}

double NavStudentTrainer::beta() const { return config_.beta_start * std::pow(config_.beta_decay, iteration_); }

void NavStudentTrainer::collect() {
  using clock = std::chrono::steady_clock;
  const int N = env_.num_envs(), T = config_.steps_per_env, A = env_.action_dim();
  const int od = env_.obs_layout().size(), cd = env_.critic_layout().size(), L = teacher_->latent_dim();
  const double b = beta();
  std::vector<float> obs(static_cast<size_t>(N) * od), crit(static_cast<size_t>(N) * cd);
  std::vector<float> label_a(static_cast<size_t>(N) * A), label_z(static_cast<size_t>(N) * L);
  Chunk chunk;
  chunk.memory = memory_.clone();
  chunk.obs = torch::zeros({T, N, od});
  chunk.action = torch::zeros({T, N, A});
  chunk.latent = torch::zeros({T, N, L});
  chunk.dones = torch::zeros({T, N});
  StepResult res;
  double env_s = 0, teacher_s = 0, student_s = 0, teacher_share = 0;
  torch::NoGradGuard guard;
  for (int t = 0; t < T; ++t) {
    auto t0 = clock::now();
    env_.observe(obs.data(), crit.data());
    auto t1 = clock::now();
    // the teacher's labels from the privileged state (the maps and the final goal), torch-free per robot
    parallel_for(N, [&](int64_t i) {
      const std::vector<float> s(crit.begin() + i * cd, crit.begin() + (i + 1) * cd);
      std::vector<float> z;
      const std::vector<float> a = teacher_->act(s, &z);
      std::copy(a.begin(), a.end(), label_a.begin() + i * A);
      std::copy(z.begin(), z.end(), label_z.begin() + i * L);
    });
    auto t2 = clock::now();
    const auto o = normalize(torch::from_blob(obs.data(), {N, od}, torch::kFloat32));
    const auto la = torch::from_blob(label_a.data(), {N, A}, torch::kFloat32).clone();
    const auto lz = torch::from_blob(label_z.data(), {N, L}, torch::kFloat32).clone();
    const auto mine = student_->forward(o.unsqueeze(0), memory_, torch::zeros({1, N})).action[0];
    const auto use_teacher = torch::bernoulli(torch::full({N, 1}, b), gen_);
    teacher_share += use_teacher.mean().item<double>();
    const auto act = (use_teacher * la + (1 - use_teacher) * mine).contiguous();
    auto t3 = clock::now();
    env_.step(act.data_ptr<float>(), res);
    std::vector<float> done(N);
    for (int i = 0; i < N; ++i) done[i] = res.terminated[i] || res.truncated[i];
    const auto d = torch::from_blob(done.data(), {N}, torch::kFloat32).clone();
    memory_ = memory_ * (1.0 - d).view({1, -1, 1});
    chunk.obs[t] = o;
    chunk.action[t] = la;
    chunk.latent[t] = lz;
    chunk.dones[t] = d;
    for (const auto& [k, v] : res.extras) extras_[k] = v;
    auto t4 = clock::now();
    env_s += std::chrono::duration<double>(t1 - t0).count() + std::chrono::duration<double>(t4 - t3).count();
    teacher_s += std::chrono::duration<double>(t2 - t1).count();
    student_s += std::chrono::duration<double>(t3 - t2).count();
  }
  dataset_.push_back(std::move(chunk));
  while (static_cast<int>(dataset_.size()) > config_.dataset_chunks) dataset_.pop_front();
  samples_ += static_cast<int64_t>(T) * N * world_size_of(group_);  // every rank's
  const auto it = extras_.find("nav/success_rate");
  if (it != extras_.end()) success_ = it->second;
  extras_["beta"] = b;
  extras_["teacher_share"] = teacher_share / T;
  extras_["time/env_s"] = env_s;
  extras_["time/teacher_s"] = teacher_s;
  extras_["time/student_s"] = student_s;
}

void NavStudentTrainer::learn() {
  if (dataset_.empty()) return;
  // each term's per-channel variance over the aggregated dataset (SPEC §5's loss in one unit: the
  // share of the label's variance left unexplained, as the low-level student's `variance` scale)
  std::vector<torch::Tensor> as, zs;
  for (const Chunk& c : dataset_) as.push_back(c.action.flatten(0, 1)), zs.push_back(c.latent.flatten(0, 1));
  const auto var_c = torch::cat(as).var(0).clamp_min(1e-6), var_z = torch::cat(zs).var(0).clamp_min(1e-6);
  double sum_c = 0, sum_z = 0;
  const int64_t K = static_cast<int64_t>(dataset_.size()), B = std::min<int64_t>(config_.chunks_per_batch, K);
  for (int u = 0; u < config_.updates_per_iteration; ++u) {
    // B distinct chunks at random, side by side along the batch: truncated bptt over the chunk's T
    // steps from the memory stored with it
    const auto pick = torch::randperm(K, gen_).slice(0, 0, B);
    std::vector<torch::Tensor> obs, act, lat, dones, mem;
    for (int64_t k = 0; k < B; ++k) {
      const Chunk& c = dataset_[pick[k].item<int64_t>()];
      obs.push_back(c.obs), act.push_back(c.action), lat.push_back(c.latent), dones.push_back(c.dones);
      mem.push_back(c.memory);
    }
    auto memory = torch::cat(mem, 1);
    const auto out = student_->forward(torch::cat(obs, 1), memory, torch::cat(dones, 1));
    const auto lc = unexplained_share(out.action, torch::cat(act, 1), var_c);
    const auto lz = unexplained_share(out.latent, torch::cat(lat, 1), var_z);
    const auto loss = lc + config_.latent_weight * lz;
    optimizer_->zero_grad();
    loss.backward();
    double unused = 0;
    average_gradients(group_, student_->parameters(), true, unused);  // the ranks' mean (issue #47)
    torch::nn::utils::clip_grad_norm_(student_->parameters(), config_.max_grad_norm);
    optimizer_->step();
    sum_c += lc.item<double>(), sum_z += lz.item<double>();
  }
  const int steps = config_.updates_per_iteration;
  losses_ = {sum_c / std::max(1, steps), sum_z / std::max(1, steps)};
}

std::string NavStudentTrainer::close_iteration(const IterationTime& time) {
  wall_s_ += time.total();
  ++iteration_;
  const double rate =
      static_cast<double>(config_.steps_per_env) * env_.num_envs() * world_size_of(group_) / time.total();
  const std::string row =
      fmt::format("{},{},{:.3f},{:.4f},{:.6g},{:.6g},{:.4f},{:.1f},{:.3f},{:.3f}", iteration_, samples_, wall_s_,
                  success_, losses_[0], losses_[1], extras_["beta"], rate, time.collect_s, time.learn_s);
  metrics_.add(row, extras_, "beta");
  if (rank() == 0) metrics_.write(out_ / "metrics.csv");
  return fmt::format("success {:.2f}, loss c {:.3f} z {:.3f}, beta {:.2f}, {:.0f} samples/s", success_, losses_[0],
                     losses_[1], extras_["beta"], rate);
}

std::string NavStudentTrainer::summary() const { return fmt::format("success {:.2f}", success_); }

void NavStudentTrainer::save() {
  check_replicas_agree(group_, student_->parameters());
  const fs::path path = rank_checkpoint_path(out_, group_);
  fs::create_directories(path.parent_path());
  save_checkpoint(path);
  if (rank() != 0) return;
  export_policy(out_ / "student.safetensors");
}

void NavStudentTrainer::train(bool progress) { run_training(*this, config_, "dagger " + config_.task, out_, progress); }

void NavStudentTrainer::save_checkpoint(const fs::path& path) const {
  save_distillation_checkpoint(
      path, *student_, *optimizer_, gen_,
      {{static_cast<double>(iteration_), static_cast<double>(samples_), wall_s_, success_}, env_.save_state(),
       metrics_.serialize(), {}, world_size_of(group_)});
}

void NavStudentTrainer::load_checkpoint(const fs::path& path) {
  const DistillationCheckpoint c = load_distillation_checkpoint(path, *student_, *optimizer_, gen_);
  require_world_size(c.world_size, group_, path.string());
  if (c.counters.size() < 4) throw Error(path.string() + ": not a high-level student's checkpoint");
  iteration_ = static_cast<int>(c.counters[0]);
  samples_ = static_cast<int64_t>(c.counters[1]);
  wall_s_ = c.counters[2];
  success_ = c.counters[3];
  env_.load_state(c.env_state);
  if (rank() == 0) metrics_.restore(c.metrics, out_ / "metrics.csv");
  // the dataset is not checkpointed (it refills from the resumed student's roll-outs), and the
  // episodes restart: the acting memory starts cleared
  memory_ = student_->initial_memory(env_.num_envs());
}

void NavStudentTrainer::resume() {
  load_checkpoint(rank_checkpoint_path(out_, group_));  // each rank its own whole checkpoint
  check_replicas_agree(group_, student_->parameters());
}

void NavStudentTrainer::export_policy(const fs::path& path) const {
  std::map<std::string, std::string> md = env_.metadata();
  md["task"] = "navigation-student";
  md["config"] = config_.source_yaml;
  md["iteration"] = std::to_string(iteration_);
  md["samples"] = std::to_string(samples_);
  md["teacher"] = config_.teacher.string();
  const SafetensorsFile f = nav_student_file(student_, env_.obs_layout(), mean_, var_, eps_, md);
  save_safetensors(f, path);
}

}  // namespace hipan
