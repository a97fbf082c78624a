#include "hipan/core/files.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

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

// a folder written whole or not at all (hipan eval nav, hipan view): an unfinished one vanishes and
// leaves the old folder as it was; a committed one replaces it, with nothing left beside it
TEST(Files, AFolderTransactionReplacesTheOldFolderWholeOrNotAtAll) {
  const hipan::testing::TempDir dir("folder");
  const std::filesystem::path target = dir / "out";
  hipan::write_file_atomic(target / "a.txt", "old");
  try {
    hipan::FolderTransaction f(target);
    hipan::write_file_atomic(f.path() / "a.txt", "half");
    throw std::runtime_error("killed");
  } catch (const std::runtime_error&) {
  }
  std::ifstream a(target / "a.txt");
  std::string text((std::istreambuf_iterator<char>(a)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "old");
  {
    hipan::FolderTransaction f(target);
    hipan::write_file_atomic(f.path() / "b.txt", "new");
    f.commit();
  }
  EXPECT_FALSE(std::filesystem::exists(target / "a.txt"));
  EXPECT_TRUE(std::filesystem::exists(target / "b.txt"));
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) ++entries, (void)e;
  EXPECT_EQ(entries, 1);  // no .tmp- or .old- folder beside it
}

}  // namespace hipan
