// task files (hipan-tasks/1): json text -> TaskSet. what parses must save and load to the same tasks.
#include <nlohmann/json.hpp>

#include "fuzz_input.h"
#include "hipan/core/files.h"
#include "hipan/world/tasks.h"

using namespace hipan;

HIPAN_FUZZ_TARGET(tasks) {
  TaskSet tasks;
  if (!fuzz::accepts([&] { tasks = tasks_from_json(parse_json(fuzz::text(data, size), "fuzz.json"), "fuzz.json"); })) {
    return 0;
  }
  for (const NavTask& t : tasks.tasks) {
    if (!(t.shortest_path_m > 0) || !t.start.allFinite() || !t.goal.allFinite()) {
      fuzz::finding("a task file was accepted with a non-finite pose or a path length that is not positive");
    }
  }
  return 0;
}
