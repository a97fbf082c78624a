// training across processes from the outside (issue #47): `hipan launch` with 2 ranks on
// 127.0.0.1, a rank killed mid-run, a resume with another world size (cart-pole to its target with
// 2 ranks: launch_learning_test.cc, slow).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../test_dirs.h"
#include "hipan_process.h"

using namespace hipan::testing;
namespace fs = std::filesystem;

TEST(Launch, TwoRanksTrainOneRunThatCountsBothRanksSamples) {
  const hipan::testing::TempDir dir("launch_two");
  const fs::path run_dir = dir / "run";
  const Result r = run(dir, "launch --nproc 2 -- train --config " + cartpole() + " --out " + run_dir.string() +
                                " --iterations 4");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("launch: ranks 0..1 of 2"), std::string::npos) << r.err;
  EXPECT_EQ(lines_of(r.out).size(), 1u) << r.out;  // rank 0 alone reports
  EXPECT_EQ(lines_of(read_text(run_dir / "metrics.csv")).size(), 5u);
  EXPECT_EQ(last_value(run_dir / "metrics.csv", "samples"), 2 * 4 * 32 * 24);  // the config's 32 envs x 24 steps, per rank
  EXPECT_TRUE(fs::exists(run_dir / "ranks" / "1.pt"));
  // one process resuming what two ranks wrote: refused by name (exit 2)
  const Result one = run(dir, "train --config " + cartpole() + " --out " + run_dir.string() + " --resume");
  EXPECT_EQ(one.code, 2) << one.err;
  EXPECT_NE(one.err.find("written by a run of 2 ranks, resumed with 1"), std::string::npos) << one.err;
  // the same two ranks resume
  const Result two = run(dir, "launch --nproc 2 -- train --config " + cartpole() + " --out " + run_dir.string() +
                                  " --iterations 6 --resume");
  ASSERT_EQ(two.code, 0) << two.err;
  EXPECT_EQ(lines_of(read_text(run_dir / "metrics.csv")).size(), 7u);
}

TEST(Launch, AKilledRankStopsTheOtherWithAMessageWithinTheTimeout) {
  const hipan::testing::TempDir dir("launch_kill");
  const fs::path run_dir = dir / "run";
  const int port = 20000 + static_cast<int>(getpid() % 20000);
  std::vector<pid_t> pids;
  for (int rank = 0; rank < 2; ++rank) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      setenv("WORLD_SIZE", "2", 1);
      setenv("RANK", std::to_string(rank).c_str(), 1);
      setenv("MASTER_ADDR", "127.0.0.1", 1);
      setenv("MASTER_PORT", std::to_string(port).c_str(), 1);
      setenv("HIPAN_DIST_TIMEOUT", "10", 1);
      const std::string err = (dir / ("stderr" + std::to_string(rank) + ".txt")).string();
      if (freopen(err.c_str(), "w", stderr) == nullptr || freopen("/dev/null", "w", stdout) == nullptr) _exit(126);
      const std::string bin = hipan::testing::hipan(), cfg = cartpole(), out = run_dir.string();
      execl(bin.c_str(), "hipan", "--threads", "1", "train", "--config", cfg.c_str(), "--out", out.c_str(),
            "--iterations", "100000", static_cast<char*>(nullptr));
      _exit(127);
    }
    pids.push_back(pid);
  }
  // once rank 0 has written its first rows, rank 1 is killed
  const auto start = std::chrono::steady_clock::now();
  while (!fs::exists(run_dir / "metrics.csv") && std::chrono::steady_clock::now() - start < std::chrono::seconds(60)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_TRUE(fs::exists(run_dir / "metrics.csv")) << read_text(dir / "stderr0.txt");
  kill(pids[1], SIGKILL);
  waitpid(pids[1], nullptr, 0);
  const auto killed = std::chrono::steady_clock::now();
  int status = 0;
  pid_t done = 0;
  while ((done = waitpid(pids[0], &status, WNOHANG)) == 0 &&
         std::chrono::steady_clock::now() - killed < std::chrono::seconds(30)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (done == 0) {
    kill(pids[0], SIGKILL);
    waitpid(pids[0], nullptr, 0);
    FAIL() << "rank 0 still ran 30 s after rank 1 was killed";
  }
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
  EXPECT_LT(waited, 10 + 10.0);  // the timeout, and the time to notice
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string err = read_text(dir / "stderr0.txt");
  EXPECT_NE(err.find("rank 0 of 2: "), std::string::npos) << err;
  EXPECT_NE(err.find("another rank stopped"), std::string::npos) << err;
}

TEST(Launch, TheShardedBenchmarkWritesTheOneProcessRunsFolderByteForByte) {
  const hipan::testing::TempDir dir("launch_eval");
  const std::string args = "eval nav --method bug --family room --tasks-per-band 2 --seeds 2 --out ";
  ASSERT_EQ(run(dir, args + (dir / "one").string()).code, 0);
  const Result r = run(dir, "launch --nproc 2 -- " + args + (dir / "two").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("rank 1 of 2: 6 episodes sent to rank 0"), std::string::npos) << r.err;
  int files = 0;
  for (const auto& f : fs::recursive_directory_iterator(dir / "one")) {
    if (!f.is_regular_file()) continue;
    const fs::path other = dir / "two" / fs::relative(f.path(), dir / "one");
    EXPECT_EQ(read_text(f.path()), read_text(other)) << other;
    ++files;
  }
  EXPECT_GE(files, 4);  // episodes.csv, summary.json, table.md and the trajectories
}
