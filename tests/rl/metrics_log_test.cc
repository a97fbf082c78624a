#include "hipan/rl/metrics_log.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include "../test_dirs.h"

namespace hipan {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(MetricsLog, KeysFirstSeenStayAndLaterOnesGoLast) {
  MetricsLog log("iteration,samples");
  log.add("1,10", {{"b", 2}, {"a", 1}, {"skip", 9}}, "skip");
  log.add("2,20", {{"a", 3}, {"b", 4}, {"aa", 5}});  // a new key: a new last column
  const testing::TempDir dir("metrics_log");
  const fs::path csv = dir / "metrics.csv";
  log.write(csv);
  EXPECT_EQ(read(csv), "iteration,samples,a,b,aa\n1,10,1,2,\n2,20,3,4,5\n");
  // the checkpoint's text restores the same log, and it goes on in the same columns
  MetricsLog back("iteration,samples");
  back.restore(log.serialize(), fs::path("/nonexistent"));
  back.add("3,30", {{"aa", 6}, {"b", 7}, {"a", 8}});
  back.write(csv);
  EXPECT_EQ(read(csv), "iteration,samples,a,b,aa\n1,10,1,2,\n2,20,3,4,5\n3,30,8,7,6\n");
}

TEST(MetricsLog, AnOlderCheckpointTakesItsHeaderAndRowsFromTheCsv) {
  // older checkpoints held rows without a header; the run's metrics.csv has both
  const testing::TempDir dir("metrics_legacy");
  const fs::path csv = dir / "metrics.csv";
  {
    std::ofstream out(csv);
    out << "iteration,samples,x,y\n1,10,1,2\n2,20,3,4\n3,30,5,6\n";  // one row past the checkpoint
  }
  MetricsLog log("iteration,samples");
  log.restore("1,10,1,2\n2,20,3,4\n", csv);
  EXPECT_EQ(log.rows(), 2u);
  ASSERT_EQ(log.keys(), (std::vector<std::string>{"x", "y"}));
  log.add("3,30", {{"y", 7}, {"x", 8}, {"z", 9}});
  log.write(csv);
  EXPECT_EQ(read(csv), "iteration,samples,x,y,z\n1,10,1,2,\n2,20,3,4,\n3,30,8,7,9\n");
  // without the csv the rows stay and the keys come from the next row
  MetricsLog bare("iteration,samples");
  bare.restore("1,10,1,2\n", fs::path("/nonexistent"));
  EXPECT_EQ(bare.rows(), 1u);
  EXPECT_TRUE(bare.keys().empty());
}

}  // namespace
}  // namespace hipan
