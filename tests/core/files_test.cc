#include "hipan/core/files.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "hipan/core/error.h"

namespace hipan {

namespace fs = std::filesystem;

TEST(Files, AtomicWriteLeavesOnlyTheFinishedFile) {
  const fs::path dir = fs::temp_directory_path() / "hipan_files_test";
  fs::remove_all(dir);
  write_file_atomic(dir / "sub" / "a.txt", "hello");
  EXPECT_EQ(read_file(dir / "sub" / "a.txt"), "hello");
  write_file_atomic(dir / "sub" / "a.txt", "again");
  EXPECT_EQ(read_file(dir / "sub" / "a.txt"), "again");
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir / "sub")) entries += e.is_regular_file();
  EXPECT_EQ(entries, 1);  // no temporary left behind
  fs::remove_all(dir);
}

TEST(Files, MalformedJsonNamesTheFile) {
  const fs::path p = fs::temp_directory_path() / "hipan_bad.json";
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
