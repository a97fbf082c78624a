// metrics.csv of a training run: fixed columns, then the env's logged extras by name. A key
// is a column for good once seen; one that appears later (a run resumed on newer code that
// logs more) becomes a new last column, blank in the earlier rows, so no row ever shifts
// under the header. The log travels in the checkpoint with its header.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace hipan {

class MetricsLog {
 public:
  /// `fixed_header`: the fixed columns, comma separated ("iteration,samples,...").
  explicit MetricsLog(std::string fixed_header);

  /// Appends a row: the fixed columns (already formatted, comma separated), then the extras under
  /// their columns; `skip` names extras that are not columns.
  void add(const std::string& fixed_row, const std::map<std::string, double>& extras, const std::string& skip = "");
  /// Writes the csv atomically (every row padded to the header's width).
  void write(const std::filesystem::path& path) const;
  /// Header line and rows, for a checkpoint.
  std::string serialize() const;
  /// From a checkpoint's text. A checkpoint of an older version held the rows without their
  /// header: then the header, and the rows, come from `legacy_csv` (the run's metrics.csv, the
  /// first `rows` of them, its record written beside the checkpoint) when it has them.
  void restore(const std::string& text, const std::filesystem::path& legacy_csv);

  size_t rows() const { return rows_.size(); }
  const std::vector<std::string>& keys() const { return keys_; }

 private:
  std::string fixed_;
  int fixed_count_{0};
  std::vector<std::string> keys_, rows_;
  std::string header() const;
};

}  // namespace hipan
