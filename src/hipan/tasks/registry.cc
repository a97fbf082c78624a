#include "hipan/tasks/registry.h"

#include <fmt/format.h>

#include "hipan/core/error.h"
#include "hipan/tasks/classic.h"
#include "hipan/tasks/locomotion.h"
#include "hipan/tasks/navigation.h"

namespace hipan {

std::vector<std::string> task_names() { return {"cartpole", "cartpole-partial", "pendulum", "pendulum-partial", "locomotion", "navigation"}; }

std::unique_ptr<VecEnv> make_task(const std::string& name, const ConfigReader& env, int num_envs, uint64_t seed) {
  if (name == "locomotion") return make_locomotion(env, num_envs, seed);
  if (name == "navigation") return make_navigation(env, num_envs, seed);
  ClassicConfig c;
  c.num_envs = num_envs;
  c.seed = seed;
  c.hide_velocities = name.ends_with("-partial") || env.get_bool("hide_velocities", false);
  if (name.starts_with("cartpole")) return make_cartpole(c);
  if (name.starts_with("pendulum")) return make_pendulum(c);
  throw UsageError(fmt::format("unknown task '{}' (known: {})", name, fmt::join(task_names(), ", ")));
}

}  // namespace hipan
