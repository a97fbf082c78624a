// a fresh directory per test: two test runs on one machine (or two tests of
// one run side by side under ctest -j) never share a file name, and the
// directory is removed when the test ends.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace hipan::testing {

class TempDir {
 public:
  /// Makes <tmp>/hipan_<tag>_XXXXXX (mkdtemp: unique and created atomically).
  explicit TempDir(const std::string& tag) {
    std::string pattern = (std::filesystem::temp_directory_path() / ("hipan_" + tag + "_XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + pattern);
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  operator const std::filesystem::path&() const { return path_; }  // NOLINT: a directory is a path
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// A tag for the running test: Suite_Name (parameterised tests included), safe in a file name.
inline std::string current_test_tag() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string tag = info ? std::string(info->test_suite_name()) + "_" + info->name() : "test";
  for (char& ch : tag) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return tag;
}

}  // namespace hipan::testing
