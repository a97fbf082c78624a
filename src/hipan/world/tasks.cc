#include "hipan/world/tasks.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "hipan/core/error.h"
#include "hipan/core/files.h"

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

TaskSet load_tasks(const std::filesystem::path& path) {
  const json j = read_json(path);
  const std::string origin = path.string();
  auto fail = [&](const std::string& field, const std::string& expected) {
    throw Error(origin + ": field '" + field + "': expected " + expected);
  };
  if (!j.is_object() || !j.contains("format") || j["format"] != kTasksFormat) {
    fail("format", std::string("\"") + kTasksFormat + "\"");
  }
  TaskSet t;
  if (j.contains("world") && j["world"].is_object()) {
    t.world_family = j["world"].value("family", "");
    t.world_seed = j["world"].value("seed", uint64_t{0});
  }
  t.seed = j.value("seed", uint64_t{0});
  if (!j.contains("tasks") || !j["tasks"].is_array()) fail("tasks", "a list of tasks");
  auto numbers = [&](const json& v, size_t n, const std::string& field) {
    if (!v.is_array() || v.size() != n) fail(field, std::to_string(n) + " numbers");
    std::vector<double> out;
    for (const auto& e : v) {
      if (!e.is_number() || !std::isfinite(e.get<double>())) fail(field, "finite numbers");
      out.push_back(e.get<double>());
    }
    return out;
  };
  for (size_t i = 0; i < j["tasks"].size(); ++i) {
    const json& e = j["tasks"][i];
    const std::string f = "tasks[" + std::to_string(i) + "]";
    if (!e.is_object()) fail(f, "an object");
    NavTask k;
    if (!e.contains("id") || !e["id"].is_number_integer()) fail(f + ".id", "an integer");
    k.id = e["id"].get<int>();
    const auto band = numbers(e.value("band", json()), 2, f + ".band");
    const auto start = numbers(e.value("start", json()), 3, f + ".start");
    const auto goal = numbers(e.value("goal", json()), 3, f + ".goal");
    k.band = {band[0], band[1]};
    k.start = {start[0], start[1], start[2]};
    k.goal = {goal[0], goal[1], goal[2]};
    if (!e.contains("shortest_path_m") || !e["shortest_path_m"].is_number() ||
        !(e["shortest_path_m"].get<double>() > 0)) {
      fail(f + ".shortest_path_m", "a positive number (metres)");
    }
    k.shortest_path_m = e["shortest_path_m"].get<double>();
    t.tasks.push_back(k);
  }
  return t;
}

}  // namespace hipan
