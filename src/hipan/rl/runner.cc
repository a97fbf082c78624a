#include "hipan/rl/runner.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>

#include "hipan/core/files.h"
#include "hipan/core/progress.h"

namespace hipan {

void RunSettings::read_run_settings(const ConfigReader& c) {
  task = c.require_string("task");
  num_envs = static_cast<int>(c.get_int("num_envs", num_envs));
  iterations = static_cast<int>(c.get_int("iterations", iterations));
  seed = static_cast<uint64_t>(c.get_int("seed", 0));
  save_interval = static_cast<int>(c.get_int("save_interval", save_interval));
  save_minutes = c.get_positive("save_minutes", save_minutes);
  torch_threads = static_cast<int>(c.get_int("torch_threads", torch_threads));
  max_wall_hours = c.get_positive("max_wall_hours", max_wall_hours);
  snapshot_interval = static_cast<int>(c.get_int("snapshot_interval", snapshot_interval));
  if (snapshot_interval < 0) c.fail("snapshot_interval", "iterations between kept policies, 0 for none");
  if (num_envs < 1 || iterations < 0 || save_interval < 1 || torch_threads < 1) {
    c.fail("num_envs", "positive num_envs, save_interval and torch_threads, and iterations >= 0");
  }
  source_yaml = YAML::Dump(c.node());
}

namespace {

// the exported policies of DIR (its *.safetensors, as the last save wrote them), copied whole into
// DIR/snapshots/ITER/
void keep_snapshot(const std::filesystem::path& out, int iteration) {
  const std::filesystem::path dir = out / "snapshots" / std::to_string(iteration);
  std::filesystem::create_directories(dir);
  for (const auto& entry : std::filesystem::directory_iterator(out)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".safetensors") continue;
    write_file_atomic(dir / entry.path().filename(), read_file(entry.path()));
  }
}

}  // namespace

std::atomic<bool>& training_stop_requested() {
  static std::atomic<bool> flag{false};
  return flag;
}

void run_training(TrainingAlgorithm& algo, const RunSettings& s, const std::string& label,
                  const std::filesystem::path& out, bool progress) {
  using clock = std::chrono::steady_clock;
  auto seconds = [](clock::time_point a, clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
  const bool writer = algo.rank() == 0;  // a distributed run's files are rank 0's (issue #47)
  if (writer) {
    write_file_atomic(out / "config.yaml", s.source_yaml);
    // and every config file the run's set-up read (sim.yaml, the randomisation presets, the worlds,
    // the response model ...), as they were: DIR/inputs.yaml, path -> text (issue #23)
    YAML::Emitter inputs;
    inputs << YAML::BeginMap;
    for (const auto& [path, text] : ConfigReader::loaded_files()) inputs << YAML::Key << path << YAML::Value << YAML::Literal << text;
    inputs << YAML::EndMap;
    write_file_atomic(out / "inputs.yaml", std::string(inputs.c_str()) + "\n");
  }
  // a quiet run silences its own line only, not every later one in the process
  Progress line(label, s.iterations, "it", !progress || !writer);
  line.skip(algo.iteration());
  auto last_save = clock::now();
  // every rank runs the same iterations and saves at the same ones: a stop request or the wall cap
  // on any rank stops them all, a save due on any rank saves them all
  auto stop_now = [&]() -> bool {
    return algo.agree({training_stop_requested() || algo.wall_s() >= 3600.0 * s.max_wall_hours})[0];
  };
  while (algo.iteration() < s.iterations && !stop_now()) {
    const auto start = clock::now();
    algo.collect();
    const auto mid = clock::now();
    algo.learn();
    const IterationTime time{seconds(start, mid), seconds(mid, clock::now())};
    const std::string note = algo.close_iteration(time);
    line.advance(1, note + wall_cap_note(algo.wall_s(), s.max_wall_hours));
    const bool snapshot = s.snapshot_interval > 0 && algo.iteration() % s.snapshot_interval == 0;
    const bool due = algo.agree({seconds(last_save, clock::now()) / 60.0 >= s.save_minutes})[0];
    if (snapshot || algo.iteration() % s.save_interval == 0 || due) {
      algo.save();  // a run in progress can be evaluated as it goes
      last_save = clock::now();
    }
    if (snapshot && writer) keep_snapshot(out, algo.iteration());
  }
  line.finish(algo.summary());
  algo.save();
}

EpisodeTracker::EpisodeTracker(int num_envs, size_t keep) : keep_(keep), return_(num_envs, 0), length_(num_envs, 0) {}

void EpisodeTracker::record(const StepResult& step) {
  for (size_t i = 0; i < return_.size(); ++i) {
    return_[i] += step.rewards[i];
    length_[i] += 1;
    if (step.terminated[i] || step.truncated[i]) {
      finished_.emplace_back(return_[i], length_[i]);
      if (finished_.size() > keep_) finished_.pop_front();
      return_[i] = length_[i] = 0;
    }
  }
}

double EpisodeTracker::mean_return() const {
  if (finished_.empty()) return 0;
  double s = 0;
  for (const auto& [r, l] : finished_) s += r;
  return s / finished_.size();
}

double EpisodeTracker::mean_length() const {
  if (finished_.empty()) return 0;
  double s = 0;
  for (const auto& [r, l] : finished_) s += l;
  return s / finished_.size();
}

void EpisodeTracker::restore(const std::vector<float>& returns, const std::vector<float>& lengths) {
  finished_.clear();
  for (size_t i = 0; i < returns.size(); ++i) finished_.emplace_back(returns[i], i < lengths.size() ? lengths[i] : 0.0f);
}

void EpisodeTracker::restore_current(const std::vector<float>& returns, const std::vector<float>& lengths) {
  std::copy_n(returns.begin(), std::min(returns.size(), return_.size()), return_.begin());
  std::copy_n(lengths.begin(), std::min(lengths.size(), length_.size()), length_.begin());
}

void EpisodeTracker::clear_current() {
  std::fill(return_.begin(), return_.end(), 0.0f);
  std::fill(length_.begin(), length_.end(), 0.0f);
}

}  // namespace hipan
