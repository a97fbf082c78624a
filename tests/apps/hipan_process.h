// running the hipan binary from a test: its exit code, stdout and stderr, and a run's metrics.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace hipan::testing {

struct Result {
  int code{0};
  std::string out, err;
};

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

inline std::string hipan() { return std::string(HIPAN_BINARY_DIR) + "/bin/hipan"; }
inline std::string cartpole() { return std::string(HIPAN_SOURCE_DIR) + "/configs/train/cartpole.yaml"; }

/// `hipan ARGS`, its output kept in dir.
inline Result run(const std::filesystem::path& dir, const std::string& args) {
  const std::filesystem::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = hipan() + " " + args + " > " + out.string() + " 2> " + err.string();
  const int status = std::system(cmd.c_str());
  return {WEXITSTATUS(status), read_text(out), read_text(err)};
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

/// The value of `column` in a metrics.csv's last row.
inline double last_value(const std::filesystem::path& csv, const std::string& column) {
  const auto rows = lines_of(read_text(csv));
  auto split = [](const std::string& l) {
    std::vector<std::string> f;
    std::stringstream s(l);
    for (std::string x; std::getline(s, x, ',');) f.push_back(x);
    return f;
  };
  if (rows.size() < 2) {
    ADD_FAILURE() << csv << " has no rows";
    return 0;
  }
  const auto header = split(rows.front()), last = split(rows.back());
  for (size_t i = 0; i < header.size() && i < last.size(); ++i) {
    if (header[i] == column) return std::stod(last[i]);
  }
  ADD_FAILURE() << "no column " << column << " in " << csv;
  return 0;
}

}  // namespace hipan::testing
