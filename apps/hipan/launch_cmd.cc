// hipan launch: N local ranks of one hipan command, with torchrun's variables (issue #47)
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <iostream>
#include <thread>
#include <vector>

#include "commands.h"
#include "hipan/core/error.h"
#include "hipan/rl/distributed.h"

namespace hipan::cli {

namespace {

struct LaunchArgs {
  int nproc{2}, nnodes{1}, node_rank{0}, threads{0};
  std::string master_addr{"127.0.0.1"};
  int master_port{0};
  std::vector<std::string> command;
};

std::vector<pid_t> children;

void forward_signal(int sig) {
  for (pid_t p : children) kill(p, sig);
}

void run_launch(const LaunchArgs& a) {
  if (a.command.empty()) throw UsageError("launch: give the command after --, e.g. hipan launch --nproc 2 -- train --config FILE --out DIR");
  if (a.node_rank >= a.nnodes) throw UsageError(fmt::format("launch --node-rank {}: expected < --nnodes {}", a.node_rank, a.nnodes));
  if (a.nnodes > 1 && a.master_port == 0) {
    throw UsageError("launch --nnodes > 1: give --master-addr and --master-port, the same on every machine");
  }
  const int port = a.master_port > 0 ? a.master_port : free_loopback_port();
  const int world = a.nnodes * a.nproc;
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int threads = a.threads > 0 ? a.threads : std::max(1, static_cast<int>(cores) / a.nproc);
  bool has_threads = false;
  for (const std::string& w : a.command) has_threads |= w == "--threads" || w.rfind("--threads=", 0) == 0;
  std::vector<std::string> words{"hipan"};
  if (!has_threads) words.push_back("--threads"), words.push_back(std::to_string(threads));
  words.insert(words.end(), a.command.begin(), a.command.end());
  std::cerr << fmt::format("launch: ranks {}..{} of {} ({} thread{} each), store at {}:{}\n", a.node_rank * a.nproc,
                           a.node_rank * a.nproc + a.nproc - 1, world, threads, threads == 1 ? "" : "s", a.master_addr,
                           port);
  std::signal(SIGINT, forward_signal);
  std::signal(SIGTERM, forward_signal);
  for (int local = 0; local < a.nproc; ++local) {
    const pid_t pid = fork();
    if (pid < 0) throw Error(fmt::format("launch: fork failed ({})", std::strerror(errno)));
    if (pid == 0) {
      setenv("WORLD_SIZE", std::to_string(world).c_str(), 1);
      setenv("RANK", std::to_string(a.node_rank * a.nproc + local).c_str(), 1);
      setenv("LOCAL_RANK", std::to_string(local).c_str(), 1);
      setenv("LOCAL_WORLD_SIZE", std::to_string(a.nproc).c_str(), 1);
      setenv("MASTER_ADDR", a.master_addr.c_str(), 1);
      setenv("MASTER_PORT", std::to_string(port).c_str(), 1);
      std::vector<char*> argv;
      for (const std::string& w : words) argv.push_back(const_cast<char*>(w.c_str()));
      argv.push_back(nullptr);
      execv("/proc/self/exe", argv.data());
      std::fprintf(stderr, "launch: exec failed (%s)\n", std::strerror(errno));
      _exit(127);
    }
    children.push_back(pid);
  }
  // every rank's exit; the first failure is the launch's, and the ranks still running are given
  // their collective timeout to notice it, then stopped
  int code = 0;
  size_t left = children.size();
  auto first_failure = std::chrono::steady_clock::time_point::max();
  const double grace_s = LaunchEnv::from_environment().timeout_s + 30.0;  // HIPAN_DIST_TIMEOUT, checked
  while (left > 0) {
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid == 0) {
      if (std::chrono::steady_clock::now() - first_failure > std::chrono::duration<double>(grace_s)) {
        std::cerr << "launch: a rank failed and the others did not stop; killing them\n";
        for (pid_t p : children) kill(p, SIGKILL);
        first_failure = std::chrono::steady_clock::time_point::max();
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    if (pid < 0) break;
    --left;
    int rank = 0;
    for (size_t i = 0; i < children.size(); ++i) {
      if (children[i] == pid) rank = a.node_rank * a.nproc + static_cast<int>(i);
    }
    const int c = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (c != 0) {
      std::cerr << fmt::format("launch: rank {} exited with {}\n", rank, c);
      if (code == 0) code = c, first_failure = std::chrono::steady_clock::now();
    }
  }
  if (code != 0) throw Error(fmt::format("launch: a rank failed (exit {})", code));
}

}  // namespace

void add_launch_command(CLI::App& app, Action& action) {
  auto* launch = app.add_subcommand(
      "launch", "run a hipan command as N ranks on this machine, with torchrun's variables (WORLD_SIZE, RANK, ...)");
  auto a = std::make_shared<LaunchArgs>();
  launch->add_option("--nproc", a->nproc, "ranks on this machine (torchrun --nproc-per-node)")->check(CLI::PositiveNumber);
  launch->add_option("--nnodes", a->nnodes, "machines in the run")->check(CLI::PositiveNumber);
  launch->add_option("--node-rank", a->node_rank, "this machine's index, 0 .. nnodes - 1")->check(CLI::NonNegativeNumber);
  launch->add_option("--master-addr", a->master_addr, "rank 0's machine (its store)");
  launch->add_option("--master-port", a->master_port, "rank 0's store port (default: a free one, one machine only)")
      ->check(CLI::Range(1, 65535));
  launch->add_option("--threads-per-rank", a->threads, "each rank's --threads (default: the cores over --nproc)")
      ->check(CLI::PositiveNumber);
  launch->add_option("command", a->command, "the hipan command after --, e.g. -- train --config FILE --out DIR");
  launch->callback([&action, a] { action = [a] { run_launch(*a); }; });
}

}  // namespace hipan::cli
