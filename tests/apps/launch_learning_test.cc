// cart-pole trained by 2 ranks reaches the one-process run's target (issue #47; slow).
#include <gtest/gtest.h>

#include "../test_dirs.h"
#include "hipan_process.h"

using namespace hipan::testing;
namespace fs = std::filesystem;

TEST(Launch, TwoRankCartPoleReachesItsTarget) {
  const hipan::testing::TempDir dir("launch_cartpole");
  const fs::path run_dir = dir / "run";
  const Result r = run(dir, "launch --nproc 2 -- train --config " + cartpole() + " --out " + run_dir.string());
  ASSERT_EQ(r.code, 0) << r.err;
  // the one-process run's target (tests/rl/learning_test.cc): 475 of 500
  EXPECT_GE(last_value(run_dir / "metrics.csv", "mean_return"), 475.0);
}
