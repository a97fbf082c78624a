// the hipan cli: one file per subcommand group. each group registers its
// subcommands and sets `action`, which main runs after parsing.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "hipan/core/math.h"

namespace hipan::cli {

using Action = std::function<void()>;

struct Globals {
  int threads{0};
  int verbosity{0};
};

void add_world_commands(CLI::App& app, Action& action);
void add_plan_commands(CLI::App& app, Action& action);
void add_sense_commands(CLI::App& app, Action& action);
void add_sim_commands(CLI::App& app, Action& action);
/// `hipan sim serve ARGS`: runs the ros program hipan_sim_serve beside this binary in this process's
/// place with ARGS (issue #48; built when ros 1 is found, else a UsageError saying so).
[[noreturn]] void run_sim_serve(const std::vector<std::string>& args);
/// `hipan world export-mjcf`, registered under the world group.
void add_export_mjcf_command(CLI::App& world_app, Action& action);
void add_train_commands(CLI::App& app, Action& action);
/// `hipan launch`: N local ranks of a command, torchrun's way (issue #47).
void add_launch_command(CLI::App& app, Action& action);
void add_bench_commands(CLI::App& app, Action& action);
void add_eval_commands(CLI::App& app, Action& action);
void add_figure_commands(CLI::App& app, Action& action);
/// `hipan eval locomotion` (under the eval group) and `hipan play locomotion`.
void add_locomotion_commands(CLI::App& app, CLI::App& eval, Action& action);

/// Refuses a --dr that names no preset of configs/sim/domain_randomization.yaml (UsageError).

/// Parses "x,y" (throws UsageError naming the option).
Vec2 parse_xy(const std::string& text, const std::string& option);

}  // namespace hipan::cli
