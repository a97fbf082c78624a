// world families (configs/worlds/<name>.yaml): tile rules and weights for the
// wave function collapse, then obstacle placement. the same family and seed
// always give the same world, byte for byte.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "hipan/world/placement.h"
#include "hipan/world/wfc.h"
#include "hipan/world/world.h"

namespace hipan {

struct FamilyConfig {
  std::string name;
  std::string description;
  uint64_t benchmark_seed{0};          // the fixed benchmark world of this family
  std::vector<uint64_t> training_seeds;  // the train family's six worlds (SPEC §2)
  std::vector<uint64_t> heldout_seeds;   // validation worlds (issue #44, SPEC Departures 11): never trained on, nor the benchmark's
  Vec2 size{20.0, 20.0};               // m (SPEC §2: 20 x 20 m worlds)
  double ground_resolution{0.1};       // heightfield cell, m
  TileSet tiles;
  WfcConfig wfc;
  PlacementConfig placement;
  std::filesystem::path source;  // the yaml it came from

  static FamilyConfig from_config(const ConfigReader& c, const std::filesystem::path& dir);
  static FamilyConfig load(const std::filesystem::path& path);
};

/// Families found in configs/worlds/, sorted.
std::vector<std::string> list_families();
/// Loads configs/worlds/<name>.yaml; an unknown name is a UsageError listing the known ones.
FamilyConfig load_family(const std::string& name);

/// Generates the family's world for `seed`; `attempt` > 0 draws the obstacle placement again
/// from its own stream (the tiles and the ground stay the seed's), the redraw rule of
/// plan/task_sampler's generate_task_world.
World generate_world(const FamilyConfig& family, uint64_t seed, int attempt = 0);

/// The tile layout of a world (the first step of generate_world).
WfcResult generate_tiles(const FamilyConfig& family, uint64_t seed);

}  // namespace hipan
