// the low-level policy's training terrain (legged_gym's terrain curriculum):
// a grid of square tiles, one column per terrain type and one row per
// difficulty level, built as a world (a heightfield) so every other layer
// (maps, mujoco scene, height scans) reads it like any other world.
#pragma once

#include <string>
#include <vector>

#include "hipan/core/config.h"
#include "hipan/world/world.h"

namespace hipan {

enum class TerrainType { kFlat, kSlope, kStairsUp, kStairsDown, kHoles, kObstacles };

/// "flat", "slope", "stairs_up", "stairs_down", "holes", "obstacles".
const char* terrain_type_name(TerrainType type);

struct TerrainConfig {
  int levels{6};  // rows: difficulty d = level / (levels - 1) in [0, 1]
  std::vector<TerrainType> types{TerrainType::kFlat, TerrainType::kSlope, TerrainType::kStairsUp,
                                 TerrainType::kStairsDown, TerrainType::kHoles};  // columns
  double tile_size{5.0};    // m, square
  double border{3.0};       // m of flat ground around the grid
  double resolution{0.1};   // m per heightfield cell (legged_gym's horizontal_scale; v1-v7 trained on 0.05: issue #18)
  double platform{1.6};     // m: flat square in each tile's centre, where robots spawn
  // each type at difficulty d (legged_gym's terrain.py, scaled to our tile)
  double roughness_max{0.04};          // m: uniform noise amplitude on flat and slope tiles at d = 1
  double slope_max{0.35};              // rise per metre of the pyramid slope at d = 1
  std::array<double, 2> step_height{0.04, 0.16};  // m at d = 0 and d = 1
  double step_width{0.30};             // m
  std::array<double, 2> hole_fraction{0.05, 0.35};  // share of the tile (outside the platform) that is hole
  double hole_size{0.30};              // m, square holes on a grid of this pitch
  double hole_depth{0.30};             // m
  // obstacles (ours, issue #45: the contact a navigator makes near walls): rough flat ground with
  // walls, posts and a bar at crouch height outside the platform, the counts and the bar's
  // clearance going from [0] at d = 0 to [1] at d = 1
  std::array<double, 2> walls{2, 4};             // walls per tile
  std::array<double, 2> wall_length{0.8, 2.0};   // m, drawn uniformly
  double wall_thickness{0.15};                   // m
  double wall_height{0.5};                       // m: above the trunk, below the scan's reach
  std::array<double, 2> posts{2, 6};             // posts per tile, wall_thickness square
  std::array<double, 2> bar_clearance{0.40, 0.30};  // m, the bar's underside above the ground (one bar a tile)
  double bar_length{2.0};                        // m

  static TerrainConfig from_config(const ConfigReader& c);
  double difficulty(int level) const { return levels > 1 ? static_cast<double>(level) / (levels - 1) : 0.0; }
};

struct Terrain {
  TerrainConfig config;
  World world;
  /// The tile (level, column) that holds world point (x, y), if any.
  bool tile_of(double x, double y, int* level, int* column) const;
  /// The centre of tile (level, column) in world coordinates (on its platform).
  Vec2 tile_center(int level, int column) const;
  int columns() const { return static_cast<int>(config.types.size()); }
};

/// Builds the terrain; the noise and the holes are drawn from `seed`.
Terrain make_terrain(const TerrainConfig& config, uint64_t seed);

}  // namespace hipan
