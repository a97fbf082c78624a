// yaml configs through ConfigReader: the text is parsed, every key is asked for in one of the
// reader's forms (each getter either returns or refuses with hipan::Error), and the readers of the configs a
// user edits (worlds' placement, terrain and tiles; the robot's shape; the body tier; the
// planner and the task bands; the senses) read it, then check its unknown fields.
#include <functional>

#include "fuzz_input.h"
#include "hipan/body/body_model.h"
#include "hipan/core/config.h"
#include "hipan/plan/planner.h"
#include "hipan/plan/task_sampler.h"
#include "hipan/robot/robot_shape.h"
#include "hipan/sense/sense_config.h"
#include "hipan/world/placement.h"
#include "hipan/world/terrain.h"
#include "hipan/world/wfc.h"

using namespace hipan;

namespace {

// every key is asked for in one form, chosen by the key's text, so that one input stays cheap and
// the fuzzer reaches every form by changing the key; mappings and lists are walked into
void walk(const ConfigReader& r, int depth) {
  if (depth > 6) return;
  for (const std::string& k : r.keys()) {
    const size_t form = std::hash<std::string>{}(k) % 11;
    fuzz::accepts([&] {
      switch (form) {
        case 0: (void)r.get_double(k, 0); break;
        case 1: (void)r.get_positive(k, 1); break;
        case 2: (void)r.get_nonnegative(k, 0); break;
        case 3: (void)r.get_int(k, 0); break;
        case 4: (void)r.get_bool(k, false); break;
        case 5: (void)r.get_string(k, ""); break;
        case 6: (void)r.require_string(k); break;
        case 7: (void)r.get_strings(k, {}); break;
        case 8: (void)r.get_range(k, {0, 1}); break;
        case 9: (void)r.get_doubles(k, {}); break;
        default: (void)r.has(k); break;
      }
    });
    fuzz::accepts([&] { walk(r.child(k), depth + 1); });
    fuzz::accepts([&] {
      for (const ConfigReader& e : r.list(k)) walk(e, depth + 1);
    });
  }
}

template <class Config>
void read_as(const std::string& text) {
  fuzz::accepts([&] {
    const ConfigReader r = ConfigReader::parse(text, "fuzz.yaml");
    (void)Config::from_config(r);
    r.check_unknown();
  });
}

}  // namespace

HIPAN_FUZZ_TARGET(config) {
  const std::string text = fuzz::text(data, size);
  fuzz::accepts([&] { ConfigReader::parse(text, "fuzz.yaml").check_unknown(); });
  fuzz::accepts([&] { walk(ConfigReader::parse(text, "fuzz.yaml"), 0); });
  read_as<PlacementConfig>(text);
  read_as<TerrainConfig>(text);
  read_as<TileSet>(text);
  read_as<RobotShapeConfig>(text);
  read_as<BodyConfig>(text);
  read_as<PlannerConfig>(text);
  read_as<TaskSamplerConfig>(text);
  read_as<SenseConfig>(text);
  return 0;
}
