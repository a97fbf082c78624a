// the trainable tasks by name: `hipan train --task NAME` looks them up here.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hipan/core/config.h"
#include "hipan/rl/vec_env.h"

namespace hipan {

std::vector<std::string> task_names();

/// Makes task `name`; `env` is the config's env section. Unknown names are a UsageError.
std::unique_ptr<VecEnv> make_task(const std::string& name, const ConfigReader& env, int num_envs, uint64_t seed);

}  // namespace hipan
