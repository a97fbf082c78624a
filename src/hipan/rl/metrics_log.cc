#include "hipan/rl/metrics_log.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "hipan/core/files.h"

namespace hipan {

namespace {
std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) out.push_back(line);
  }
  return out;
}
int fields(const std::string& row) { return static_cast<int>(std::count(row.begin(), row.end(), ',')) + 1; }
}  // namespace

MetricsLog::MetricsLog(std::string fixed_header) : fixed_(std::move(fixed_header)), fixed_count_(fields(fixed_)) {}

std::string MetricsLog::header() const {
  std::string h = fixed_;
  for (const auto& k : keys_) h += "," + k;
  return h;
}

void MetricsLog::add(const std::string& fixed_row, const std::map<std::string, double>& extras, const std::string& skip) {
  for (const auto& [k, v] : extras) {
    if (k != skip && std::find(keys_.begin(), keys_.end(), k) == keys_.end()) keys_.push_back(k);
  }
  std::string row = fixed_row;
  for (const auto& k : keys_) {
    const auto it = extras.find(k);
    row += it == extras.end() ? std::string(",") : fmt::format(",{:.6g}", it->second);
  }
  rows_.push_back(row);
}

void MetricsLog::write(const std::filesystem::path& path) const {
  const int width = fixed_count_ + static_cast<int>(keys_.size());
  std::string csv = header() + "\n";
  for (const auto& r : rows_) csv += r + std::string(static_cast<size_t>(std::max(0, width - fields(r))), ',') + "\n";
  write_file_atomic(path, csv);
}

std::string MetricsLog::serialize() const {
  std::string s = header() + "\n";
  for (const auto& r : rows_) s += r + "\n";
  return s;
}

void MetricsLog::restore(const std::string& text, const std::filesystem::path& legacy_csv) {
  std::vector<std::string> lines = split_lines(text);
  keys_.clear();
  const auto take_header = [&](const std::string& h) {
    std::istringstream in(h.substr(std::min(h.size(), fixed_.size() + 1)));
    for (std::string k; std::getline(in, k, ',');) keys_.push_back(k);
  };
  if (!lines.empty() && lines.front().rfind(fixed_, 0) == 0) {
    take_header(lines.front());
    rows_.assign(lines.begin() + 1, lines.end());
    return;
  }
  // an older checkpoint: rows only
  rows_ = lines;
  std::ifstream in(legacy_csv);
  if (!in) return;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::vector<std::string> file = split_lines(ss.str());
  if (file.empty() || file.front().rfind(fixed_, 0) != 0) return;
  take_header(file.front());
  if (file.size() - 1 >= rows_.size()) rows_.assign(file.begin() + 1, file.begin() + 1 + static_cast<long>(rows_.size()));
}

}  // namespace hipan
