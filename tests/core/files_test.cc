#include "hipan/core/files.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "hipan/core/error.h"
#include "../test_dirs.h"

namespace hipan {

namespace fs = std::filesystem;

TEST(Files, AtomicWriteLeavesOnlyTheFinishedFile) {
  const testing::TempDir dir("files");
  write_file_atomic(dir / "sub" / "a.txt", "hello");
  EXPECT_EQ(read_file(dir / "sub" / "a.txt"), "hello");
  write_file_atomic(dir / "sub" / "a.txt", "again");
  EXPECT_EQ(read_file(dir / "sub" / "a.txt"), "again");
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir / "sub")) entries += e.is_regular_file();
  EXPECT_EQ(entries, 1);  // no temporary left behind
}

TEST(Files, MalformedJsonNamesTheFile) {
  const testing::TempDir dir("files_bad");
  const fs::path p = dir / "hipan_bad.json";
  write_file_atomic(p, "{\"a\": [1, 2");
  try {
    read_json(p);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("hipan_bad.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("malformed JSON"), std::string::npos);
  }
  fs::remove(p);
}

TEST(Files, UnwritableOutputIsAUsageError) {
  EXPECT_THROW(require_writable_output("/proc/hipan/nope/out.json"), UsageError);
}

}  // namespace hipan
