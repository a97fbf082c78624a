// world files (hipan-world/1): json text -> World. what parses must write back to the same json
// and parse again, and its ground must answer a height query anywhere.
#include <nlohmann/json.hpp>

#include "fuzz_input.h"
#include "hipan/core/files.h"
#include "hipan/world/world_io.h"

using namespace hipan;

HIPAN_FUZZ_TARGET(world) {
  World world;
  const bool ok = fuzz::accepts([&] { world = world_from_json(parse_json(fuzz::text(data, size), "fuzz.json"), "fuzz.json"); });
  if (!ok) return 0;
  const nlohmann::json written = world_to_json(world);
  World again;
  if (!fuzz::accepts([&] { again = world_from_json(written, "written.json"); })) {
    fuzz::finding("a world that parsed does not parse once written");
  }
  if (world_to_json(again) != written) fuzz::finding("a world's json changes when written and read again");
  for (const double f : {-0.5, 0.0, 0.37, 1.0, 1.5}) {
    (void)world.ground_height(f * world.size.x(), (1 - f) * world.size.y());
  }
  return 0;
}
