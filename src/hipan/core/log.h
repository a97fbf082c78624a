// logging through spdlog, to stderr, so stdout stays free for --json output.
#pragma once

#include <spdlog/spdlog.h>

namespace hipan {

/// Sets up the stderr logger; verbosity 0 = warnings, 1 = info, 2 = debug.
void init_logging(int verbosity);

}  // namespace hipan
