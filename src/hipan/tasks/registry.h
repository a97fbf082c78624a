// the trainable tasks by name: `hipan train --task NAME` looks them up here.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hipan/core/config.h"
#include "hipan/rl/vec_env.h"
#include "hipan/tasks/navigation.h"

namespace hipan {

std::vector<std::string> task_names();
/// What a task may need from the layers above tasks/, given by the program that trains it.
struct TaskHooks {
  PhysicsTierFactory physics;  // the navigation task's physics-tier robots (env.physics.share)
};

/// Makes task `name`; `env` is the config's env section. Unknown names are a UsageError.
std::unique_ptr<VecEnv> make_task(const std::string& name, const ConfigReader& env, int num_envs, uint64_t seed,
                                  const TaskHooks& hooks = {});

}  // namespace hipan
