// a paper's reward table read from its one file (configs/rewards/NAME.yaml):
// every field required, nothing else allowed, read once per process.
#pragma once

#include <string>
#include <vector>

#include "hipan/core/config.h"

namespace hipan {

/// The table in configs/rewards/`name`.yaml: each of `fields` present (else an Error naming it), no
/// other field (a UsageError), read into a fresh T by `read`.
template <class T, class Read>
T load_reward_table(const std::string& name, const std::vector<std::string>& fields, Read read) {
  const ConfigReader c = ConfigReader::load(config_dir() / "rewards" / (name + ".yaml"));
  c.require_fields(fields, "the table's weight or kernel (every one is written here)");
  T table;
  read(c, table);
  c.check_unknown();
  return table;
}

}  // namespace hipan
