#include "hipan/core/obs_layout.h"

#include "hipan/core/error.h"

namespace hipan {

const ObsSlice& ObsLayout::at(const std::string& slice) const {
  for (const ObsSlice& s : slices) {
    if (s.name == slice) return s;
  }
  throw Error("observation layout '" + name + "' has no slice '" + slice + "'");
}

bool ObsLayout::has(const std::string& slice) const {
  for (const ObsSlice& s : slices) {
    if (s.name == slice) return true;
  }
  return false;
}

ObsLayout ObsLayout::sequential(std::string name, const std::vector<std::pair<std::string, int>>& parts) {
  ObsLayout l;
  l.name = std::move(name);
  int offset = 0;
  for (const auto& [n, size] : parts) {
    l.slices.push_back({n, offset, size});
    offset += size;
  }
  return l;
}

bool ObsLayout::operator==(const ObsLayout& o) const {
  if (name != o.name || slices.size() != o.slices.size()) return false;
  for (size_t i = 0; i < slices.size(); ++i) {
    if (slices[i].name != o.slices[i].name || slices[i].offset != o.slices[i].offset ||
        slices[i].size != o.slices[i].size) {
      return false;
    }
  }
  return true;
}

}  // namespace hipan
