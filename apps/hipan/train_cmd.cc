// hipan train | hipan policy info
#include <fmt/format.h>

#include <csignal>
#include <iostream>
#include <sstream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "hipan/core/config.h"
#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/rl/distributed.h"
#include "hipan/rl/policy_file.h"
#include "hipan/rl/trainer_registry.h"
#include "hipan/tasks/registry.h"
#include "hipan/viz/plot.h"

namespace hipan::cli {

namespace {

struct TrainArgs {
  std::string task, config, out, from;
  std::vector<std::string> sets;  // --set KEY.PATH=VALUE over the config file
  bool resume{false};
  int iterations{-1};
  int64_t seed{-1};
};

void on_signal(int) { training_stop_requested() = true; }

// `train --from DIR`: the run in DIR again, from its resolved config and the config files it read,
// as it read them (issue #23)
std::filesystem::path replay_run(const std::string& dir) {
  const std::filesystem::path config = std::filesystem::path(dir) / "config.yaml", inputs = std::filesystem::path(dir) / "inputs.yaml";
  if (!std::filesystem::exists(config) || !std::filesystem::exists(inputs)) {
    throw UsageError(fmt::format("--from: {} is not a training run (it needs config.yaml and inputs.yaml)", dir));
  }
  std::vector<std::pair<std::string, std::string>> recorded;
  try {
    const YAML::Node files = YAML::LoadFile(inputs.string());
    if (!files.IsMap()) throw Error(fmt::format("{}: expected a mapping of path -> text", inputs.string()));
    for (const auto& f : files) {
      if (!f.first.IsScalar() || !f.second.IsScalar()) {
        throw Error(fmt::format("{}: expected each entry as a path and the file's text", inputs.string()));
      }
      recorded.emplace_back(f.first.as<std::string>(), f.second.as<std::string>());
    }
  } catch (const YAML::Exception& e) {
    throw Error(fmt::format("{}: malformed YAML ({})", inputs.string(), e.what()));
  }
  ConfigReader::replay_inputs(recorded);
  return config;
}

void run_train(const TrainArgs& a) {
  std::filesystem::path config_path = a.config;
  if (!a.from.empty()) config_path = replay_run(a.from);
  if (config_path.empty()) {
    if (a.task.empty()) throw UsageError("train: give --task NAME or --config FILE");
    config_path = config_dir() / "train" / (a.task + ".yaml");
    if (!std::filesystem::exists(config_path)) {
      throw UsageError(fmt::format("train: no config for task '{}' in {} (known tasks: {})", a.task,
                                   (config_dir() / "train").string(), fmt::join(task_names(), ", ")));
    }
  }
  require_writable_output(std::filesystem::path(a.out) / "metrics.csv");
  const ConfigReader reader = ConfigReader::load_with_sets(config_path, a.sets);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const RunOverrides overrides{a.task, a.iterations, a.seed};
  auto run = make_training_run(reader, overrides, make_task, a.out);
  const ProcessGroup* group = process_group();  // a distributed run's ranks (issue #47): rank 0 reports
  if (a.resume) {
    run->resume();
    std::cerr << fmt::format("{}resumed {} at iteration {}\n", rank_prefix(group), a.out, run->iteration());
  }
  run->train();
  if (group == nullptr || group->rank() == 0) std::cout << run->report() << "\n";
  if (training_stop_requested()) throw Error("stopped by a signal; checkpoint saved, continue with --resume");
}

void run_policy_info(const std::string& path) {
  const PolicyFile p = PolicyFile::load(path);
  std::cout << fmt::format("{}: {} policy, obs {} -> action {}\n", path, p.file().metadata.at("task"), p.obs_dim(),
                           p.action_dim());
  std::cout << "observation layout '" << p.layout().name << "':\n";
  for (const auto& s : p.layout().slices) std::cout << fmt::format("  {:24s} [{}, {})\n", s.name, s.offset, s.offset + s.size);
  std::cout << "tensors:\n";
  for (const auto& t : p.file().tensors) std::cout << fmt::format("  {:24s} {}\n", t.name, fmt::join(t.shape, " x "));
  std::cout << "metadata:\n";
  for (const auto& [k, v] : p.file().metadata) {
    if (k == "config") continue;
    std::cout << fmt::format("  {}: {}\n", k, v);
  }
}

}  // namespace

void add_train_commands(CLI::App& app, Action& action) {
  auto* train = app.add_subcommand("train", "train a registered task: ppo, or dagger for a student (algorithm: dagger)");
  auto a = std::make_shared<TrainArgs>();
  train->add_option("--task", a->task, fmt::format("task: {}", fmt::join(task_names(), ", ")));
  train->add_option("--config", a->config, "experiment yaml (default configs/train/TASK.yaml)")->check(CLI::ExistingFile);
  train->add_option("--out", a->out, "run directory: metrics.csv, config.yaml, checkpoint.pt, policy.safetensors")
      ->required();
  train->add_flag("--resume", a->resume, "continue from DIR/checkpoint.pt exactly where it stopped");
  train->add_option("--iterations", a->iterations, "override the total iterations")->check(CLI::NonNegativeNumber);
  train->add_option("--seed", a->seed, "override the seed")->check(CLI::NonNegativeNumber);
  train->add_option("--set", a->sets,
                    "override one config value, KEY.PATH=VALUE (repeatable), e.g. --set env.physics.share=0.5; "
                    "recorded in DIR/config.yaml");
  train->add_option("--from", a->from,
                    "train an earlier run again: its resolved DIR/config.yaml, and the config files it read as DIR/inputs.yaml "
                    "recorded them")
      ->excludes(train->get_option("--config"))
      ->excludes(train->get_option("--task"))
      ->excludes(train->get_option("--resume"))
      ->excludes(train->get_option("--set"));
  train->callback([&action, a] { action = [a] { run_train(*a); }; });

  auto* plot = app.add_subcommand("plot", "draw a training run's learning curves");
  auto dir = std::make_shared<std::string>(), out = std::make_shared<std::string>();
  plot->add_option("dir", *dir, "run directory (holds metrics.csv)")->required();
  plot->add_option("--out", *out, "png")->required();
  plot->callback([&action, dir, out] {
    action = [dir, out] {
      require_writable_output(*out);
      plot_training_run(*dir, *out);
      std::cout << *out << "\n";
    };
  });

  CLI::App* policy = app.add_subcommand("policy", "inspect exported policies");
  policy->require_subcommand(1);
  auto* info = policy->add_subcommand("info", "print what a policy file holds");
  auto path = std::make_shared<std::string>();
  info->add_option("file", *path, "policy .safetensors")->required();
  info->callback([&action, path] { action = [path] { run_policy_info(*path); }; });
}

}  // namespace hipan::cli
