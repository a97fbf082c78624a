#include "hipan/tier/nav_tier.h"

#include <fmt/format.h>

#include <algorithm>

#include "hipan/core/error.h"

namespace hipan {

const std::vector<std::string>& tier_names() {
  static const std::vector<std::string> names{"body", "physics"};
  return names;
}

void check_tier_name(const std::string& name, const std::string& field) {
  const auto& known = tier_names();
  if (std::find(known.begin(), known.end(), name) == known.end()) {
    throw UsageError(fmt::format("{}: unknown tier '{}' (known: {})", field, name, fmt::join(known, ", ")));
  }
}

}  // namespace hipan
