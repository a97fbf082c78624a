#include "hipan/world/tasks.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/core/json_fields.h"

namespace hipan {

using nlohmann::json;

void save_tasks(const TaskSet& t, const std::filesystem::path& path) {
  std::string out = "{\n \"format\": \"" + std::string(kTasksFormat) + "\",\n";
  out += " \"world\": " + json({{"family", t.world_family}, {"seed", t.world_seed}}).dump() + ",\n";
  out += " \"seed\": " + std::to_string(t.seed) + ",\n \"tasks\": [";
  for (size_t i = 0; i < t.tasks.size(); ++i) {
    const NavTask& k = t.tasks[i];
    const json j = {{"id", k.id},
                    {"band", {k.band[0], k.band[1]}},
                    {"start", {k.start.x(), k.start.y(), k.start.z()}},
                    {"goal", {k.goal.x(), k.goal.y(), k.goal.z()}},
                    {"shortest_path_m", k.shortest_path_m}};
    out += (i == 0 ? "\n  " : ",\n  ") + j.dump();
  }
  out += t.tasks.empty() ? "]\n}\n" : "\n ]\n}\n";
  write_file_atomic(path, out);
}

TaskSet load_tasks(const std::filesystem::path& path) { return tasks_from_json(read_json(path), path.string()); }

TaskSet tasks_from_json(const json& j, const std::string& origin) {
  const JsonFields r{origin};
  if (!j.is_object() || !j.contains("format") || j["format"] != kTasksFormat) {
    r.fail("format", std::string("\"") + kTasksFormat + "\"");
  }
  TaskSet t;
  if (j.contains("world")) {
    const json& w = j["world"];
    if (!w.is_object()) r.fail("world", "an object {family, seed}");
    if (w.contains("family")) t.world_family = r.string(w["family"], "world.family");
    if (w.contains("seed")) t.world_seed = r.seed(w["seed"], "world.seed");
  }
  if (j.contains("seed")) t.seed = r.seed(j["seed"], "seed");
  if (!j.contains("tasks") || !j["tasks"].is_array()) r.fail("tasks", "a list of tasks");
  for (size_t i = 0; i < j["tasks"].size(); ++i) {
    const json& e = j["tasks"][i];
    const std::string f = "tasks[" + std::to_string(i) + "]";
    if (!e.is_object()) r.fail(f, "an object");
    NavTask k;
    k.id = static_cast<int>(r.integer(r.get(e, "id", f + ".id"), f + ".id", 0, std::numeric_limits<int>::max(),
                                      "a non-negative integer"));
    const auto band = r.numbers(r.get(e, "band", f + ".band"), 2, f + ".band");
    const auto start = r.numbers(r.get(e, "start", f + ".start"), 3, f + ".start");
    const auto goal = r.numbers(r.get(e, "goal", f + ".goal"), 3, f + ".goal");
    k.band = {band[0], band[1]};
    k.start = {start[0], start[1], start[2]};
    k.goal = {goal[0], goal[1], goal[2]};
    k.shortest_path_m = r.number(r.get(e, "shortest_path_m", f + ".shortest_path_m"), f + ".shortest_path_m");
    if (!(k.shortest_path_m > 0)) r.fail(f + ".shortest_path_m", "a positive number (metres)");
    t.tasks.push_back(k);
  }
  return t;
}

}  // namespace hipan
