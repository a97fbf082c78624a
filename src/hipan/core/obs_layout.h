// observation blocks: a shape and named slices, declared once per block, read
// by environments, policies and exported metadata alike.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace hipan {

struct ObsSlice {
  std::string name;
  int offset{0};
  int size{0};
};

struct ObsLayout {
  std::string name;
  std::vector<ObsSlice> slices;

  int size() const { return slices.empty() ? 0 : slices.back().offset + slices.back().size; }
  /// The slice called `name`; throws Error if there is none.
  const ObsSlice& at(const std::string& name) const;
  /// Whether a slice is called `name`.
  bool has(const std::string& name) const;
  /// A layout from (name, size) pairs laid end to end.
  static ObsLayout sequential(std::string name, const std::vector<std::pair<std::string, int>>& parts);
  bool operator==(const ObsLayout& o) const;
};

}  // namespace hipan
