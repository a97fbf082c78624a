// wave function collapse, the simple tiled model (Gumin 2016): tiles with
// edge sockets, minimum-entropy cell selection with seeded tie-breaking,
// constraint propagation, and bounded restarts on contradiction.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "hipan/core/config.h"

namespace hipan {

/// Directions on the tile grid: north (+y), east (+x), south (-y), west (-x).
enum Dir : int { kNorth = 0, kEast = 1, kSouth = 2, kWest = 3 };
inline constexpr int kDx[4] = {0, 1, 0, -1};
inline constexpr int kDy[4] = {1, 0, -1, 0};
inline constexpr int opposite(int d) { return (d + 2) % 4; }

/// What a tile puts into the world.
struct TileGeometry {
  enum class Type { kFlat, kRough, kObstructed } type{Type::kFlat};
  double amplitude{0.0};   // rough: peak bump height (m)
  double wavelength{0.5};  // rough: bump wavelength (m)
  // obstructed: blocks in tile units [x0, y0, x1, y1], (0, 0) = south-west corner
  std::vector<std::array<double, 4>> blocks;
  double block_height{0.6};  // m
};

/// One tile as written in the rules file, before rotation.
struct TileDef {
  std::string name;
  double weight{1.0};
  std::array<std::string, 4> sockets;  // N, E, S, W, each read clockwise
  std::vector<int> rotations{0};       // quarter turns clockwise
  TileGeometry geometry;
};

/// A tile after rotation: the unit the solver places.
struct TileVariant {
  int tile{0};      // index into TileSet::tiles
  int rotation{0};  // quarter turns clockwise
  double weight{1.0};
  std::array<std::string, 4> sockets;
  TileGeometry geometry;  // rotated
};

/// Tiles, their variants and the adjacency they imply. two variants may sit
/// side by side when a's socket towards b equals b's socket towards a, reversed.
struct TileSet {
  double tile_size{2.0};
  std::vector<TileDef> tiles;
  std::vector<TileVariant> variants;
  std::array<std::vector<uint64_t>, 4> compatible;  // [dir][variant]: mask of allowed neighbours

  /// Reads the rules yaml (docs/world-format.md describes it).
  static TileSet from_config(const ConfigReader& config);
  static TileSet load(const std::filesystem::path& path);
  /// Overrides tile weights by name; unknown names are an error naming `where`.
  void set_weights(const std::map<std::string, double>& weights, const std::string& where);
  /// Expands rotations and builds the adjacency masks.
  void build();
  bool allowed(int a, int dir, int b) const { return (compatible[dir][a] >> b) & 1ULL; }
};

struct WfcConfig {
  int max_restarts{20};
};

struct WfcResult {
  int nx{0}, ny{0};
  std::vector<int> cells;  // (ny x nx) variant index
  int restarts{0};
  int at(int x, int y) const { return cells[static_cast<size_t>(y) * nx + x]; }
};

/// Solves an nx x ny grid; throws Error after max_restarts contradictions.
WfcResult wfc_solve(const TileSet& tiles, int nx, int ny, uint64_t seed,
                    const WfcConfig& config = {});

/// True if every pair of neighbours obeys the adjacency rules.
bool wfc_rules_hold(const TileSet& tiles, const WfcResult& result);

}  // namespace hipan
