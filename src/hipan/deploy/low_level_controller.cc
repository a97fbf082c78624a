#include "hipan/deploy/low_level_controller.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "hipan/core/error.h"
#include "hipan/core/math.h"
#include "hipan/rl/policy_file.h"

namespace hipan {

double GaitPrior::gain(const Command& cmd) const {
  if (!enabled) return 0.0;
  const double g = std::max(std::hypot(cmd[0], cmd[1]) / full_speed, std::abs(cmd[2]) / full_yaw);
  return std::min(1.0, g);
}

void GaitPrior::offsets(double phase, const Command& cmd, double* out) const {
  trot.offsets_at_phase(phase, {cmd[0], cmd[1], cmd[2]}, gain(cmd), out);
}

namespace {
// the prior's fields, as the metadata and the yaml name them
template <class F>
void for_each_gait_field(GaitPrior& g, F&& f) {
  f("frequency", g.trot.frequency);
  f("calf", g.trot.calf);
  f("stride", g.trot.stride);
  f("lateral", g.trot.lateral);
  f("turn", g.trot.turn);
  f("max_swing", g.trot.max_swing);
  f("full_speed", g.full_speed);
  f("full_yaw", g.full_yaw);
}
}  // namespace

std::string GaitPrior::to_json() const {
  if (!enabled) return "{}";
  nlohmann::json j;
  GaitPrior copy = *this;
  for_each_gait_field(copy, [&](const char* k, double& v) { j[k] = v; });
  return j.dump();
}

GaitPrior GaitPrior::from_json(const std::string& text, const std::string& origin) {
  GaitPrior g;
  if (text.empty() || text == "{}") return g;
  g.enabled = true;
  try {
    const auto j = nlohmann::json::parse(text);
    for_each_gait_field(g, [&](const char* k, double& v) { v = j.at(k).get<double>(); });
  } catch (const nlohmann::json::exception& e) {
    throw Error(origin + ": metadata 'gait': expected {frequency, calf, stride, lateral, turn, max_swing, full_speed, "
                         "full_yaw} (" + e.what() + ")");
  }
  if (g.trot.frequency <= 0 || g.full_speed <= 0 || g.full_yaw <= 0) {
    throw Error(origin + ": metadata 'gait': frequency, full_speed and full_yaw must be positive");
  }
  return g;
}

GaitPrior GaitPrior::from_config(const ConfigReader& c) {
  const std::string from = c.get_string("from", "");
  if (!from.empty()) return from_json(PolicyFile::load(from).metadata("gait", "{}"), from);
  GaitPrior g;
  g.enabled = c.get_bool("enabled", g.enabled);
  for_each_gait_field(g, [&](const char* k, double& v) { v = c.get_nonnegative(k, v); });
  if (g.trot.frequency <= 0 || g.full_speed <= 0 || g.full_yaw <= 0) {
    c.fail("frequency", "frequency, full_speed and full_yaw positive");
  }
  return g;
}

int student_obs_size(int history) { return history * proprioception_layout().size() + kNumCommands; }

int student_history(const ObsLayout& layout) {
  if (layout.name != "locomotion_student") return 0;
  return layout.at("proprioception_history").size / proprioception_layout().size();
}

LowLevelController::LowLevelController(int n, const ActionMap& map, std::shared_ptr<const PolicyFile> policy,
                                       std::shared_ptr<const PolicyFile> motion, int history)
    : map_(map), policy_(std::move(policy)), motion_(std::move(motion)), history_(history) {
  require(n > 0, "LowLevelController", "the robot count must be positive");
  if (policy_) history_ = student_history(policy_->layout());
  require(history_ >= 0, "LowLevelController", "the history must be >= 0 frames");
  const size_t frames = static_cast<size_t>(history_) * proprioception_layout().size();
  robots_.resize(n);
  for (Robot& r : robots_) {
    r.history.assign(frames, 0.0f);
    r.obs.assign(static_cast<size_t>(student_obs_size(history_)), 0.0f);
  }
}

LowLevelController LowLevelController::load(int n, const std::string& policy_file, const std::string& motion_file) {
  for (const std::string& f : {policy_file, motion_file}) {
    if (!f.empty() && !std::filesystem::exists(f)) throw UsageError(fmt::format("{}: no such low-level policy file", f));
  }
  auto policy = std::make_shared<PolicyFile>(PolicyFile::load(policy_file));
  const int h = student_history(policy->layout());
  if (h == 0 || policy->action_dim() != kNumJoints) {
    throw UsageError(fmt::format("{}: not a low-level student (layout '{}' with {} actions; expected "
                                 "'locomotion_student' with {} joint actions)",
                                 policy_file, policy->layout().name, policy->action_dim(), kNumJoints));
  }
  std::shared_ptr<const PolicyFile> motion;
  if (!motion_file.empty()) {
    auto m = std::make_shared<PolicyFile>(PolicyFile::load(motion_file));
    if (m->metadata("task") != "motion_estimator" || m->action_dim() != 5 ||
        m->obs_dim() > h * proprioception_layout().size()) {
      throw UsageError(fmt::format("{}: not a motion estimator (task '{}', {} outputs; expected 'motion_estimator' "
                                   "with 5 outputs over at most {} history values)",
                                   motion_file, m->metadata("task"), m->action_dim(), h * proprioception_layout().size()));
    }
    motion = std::move(m);
  }
  ActionMap map;
  map.gait = GaitPrior::from_json(policy->metadata("gait", "{}"), policy_file);
  return LowLevelController(n, map, std::move(policy), std::move(motion));
}

void LowLevelController::reset(int id, double phase, const float* o_p) {
  Robot& r = robots_[id];
  r.phase = phase;
  r.motion.fill(0.0f);
  const int P = proprioception_layout().size();
  for (int k = 0; k < history_; ++k) std::copy(o_p, o_p + P, r.history.begin() + static_cast<size_t>(k) * P);
  r.head = 0;
}

void LowLevelController::record(int id, const float* o_p) {
  if (history_ == 0) return;
  Robot& r = robots_[id];
  const int P = proprioception_layout().size();
  r.head = (r.head + 1) % history_;
  std::copy(o_p, o_p + P, r.history.begin() + static_cast<size_t>(r.head) * P);
}

void LowLevelController::student_obs(int id, const Command& cmd, float* out) const {
  const Robot& r = robots_[id];
  const int H = history_, P = proprioception_layout().size();
  for (int age = 0; age < H; ++age) {
    const int k = ((r.head - age) % H + H) % H;
    std::copy(r.history.begin() + static_cast<size_t>(k) * P, r.history.begin() + static_cast<size_t>(k + 1) * P,
              out + static_cast<size_t>(age) * P);
  }
  for (int c = 0; c < kNumCommands; ++c) out[static_cast<size_t>(H) * P + c] = static_cast<float>(cmd[c]);
}

void LowLevelController::map_action(int id, const Command& cmd, const float* action,
                                    float* offsets) {
  const float clip = static_cast<float>(map_.action_clip);
  for (int j = 0; j < kNumJoints; ++j) offsets[j] = std::clamp(action[j], -clip, clip);
  if (map_.gait.enabled) {
    // the prior: the network's output is a residual on the trot; the offsets are the sum
    Robot& r = robots_[id];
    const double scale = RobotSpec::go1().action_scale;
    std::array<double, kNumJoints> q{};
    map_.gait.offsets(r.phase, cmd, q.data());
    for (int j = 0; j < kNumJoints; ++j) offsets[j] += static_cast<float>(q[j] / scale);
    r.phase = std::fmod(r.phase + 2 * kPi * map_.gait.trot.frequency * map_.dt, 2 * kPi);
  }
  if (map_.target_margin >= 0) RobotSpec::go1().clamp_to_joint_range(offsets, 1, map_.target_margin);
}

void LowLevelController::act(int id, const float* o_p, const Command& cmd, float* offsets) {
  require(policy_ != nullptr, "LowLevelController::act", "no policy loaded");
  Robot& r = robots_[id];
  record(id, o_p);
  student_obs(id, cmd, r.obs.data());
  const std::vector<float> a = policy_->act(r.obs);
  if (motion_) {
    const std::vector<float> m = motion_->act(std::vector<float>(r.obs.begin(), r.obs.begin() + motion_->obs_dim()));
    std::copy(m.begin(), m.end(), r.motion.begin());
  }
  map_action(id, cmd, a.data(), offsets);
}

void LowLevelController::act_batch(const std::vector<Slot>& slots, const float* o_p, const Command* commands,
                                   float* offsets) {
  if (slots.empty()) return;
  const LowLevelController& first = *slots[0].controller;
  require(first.policy_ != nullptr, "LowLevelController::act_batch", "no policy loaded");
  for (const Slot& s : slots) {
    if (s.controller->policy_ != first.policy_ || s.controller->motion_ != first.motion_) {
      throw Error("LowLevelController::act_batch: a batch's robots run different low-level students");
    }
  }
  const int n = static_cast<int>(slots.size()), d = first.policy_->obs_dim(), P = proprioception_layout().size();
  std::vector<float> obs(static_cast<size_t>(n) * d), act(static_cast<size_t>(n) * kNumJoints);
  for (int j = 0; j < n; ++j) {
    slots[j].controller->record(slots[j].id, o_p + static_cast<size_t>(j) * P);
    slots[j].controller->student_obs(slots[j].id, commands[j], obs.data() + static_cast<size_t>(j) * d);
  }
  first.policy_->act_batch(obs.data(), n, act.data());
  if (first.motion_) {
    // its input is the student observation's first obs_dim values (the newest frames)
    const int md = first.motion_->obs_dim();
    std::vector<float> mo(static_cast<size_t>(n) * md), m(static_cast<size_t>(n) * 5);
    for (int j = 0; j < n; ++j) {
      std::copy_n(obs.begin() + static_cast<size_t>(j) * d, md, mo.begin() + static_cast<size_t>(j) * md);
    }
    first.motion_->act_batch(mo.data(), n, m.data());
    for (int j = 0; j < n; ++j) {
      std::copy_n(m.begin() + static_cast<size_t>(j) * 5, 5, slots[j].controller->robots_[slots[j].id].motion.begin());
    }
  }
  for (int j = 0; j < n; ++j) {
    slots[j].controller->map_action(slots[j].id, commands[j], act.data() + static_cast<size_t>(j) * kNumJoints,
                                    offsets + static_cast<size_t>(j) * kNumJoints);
  }
}

}  // namespace hipan
