#include "hipan/world/family.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "hipan/core/error.h"
#include "hipan/core/rng.h"

namespace hipan {

namespace fs = std::filesystem;

FamilyConfig FamilyConfig::from_config(const ConfigReader& c, const fs::path& dir) {
  FamilyConfig f;
  f.name = c.require_string("family");
  f.description = c.get_string("description", "");
  f.benchmark_seed = static_cast<uint64_t>(c.get_int("benchmark_seed", 0));
  for (double s : c.get_doubles("training_seeds", {})) f.training_seeds.push_back(static_cast<uint64_t>(s));
  for (double s : c.get_doubles("heldout_seeds", {})) f.heldout_seeds.push_back(static_cast<uint64_t>(s));
  const auto size = c.get_doubles("size", {20.0, 20.0});
  if (size.size() != 2 || !(size[0] > 0 && size[1] > 0)) {
    c.fail("size", "two positive numbers [x, y] in metres");
  }
  f.size = {size[0], size[1]};
  f.ground_resolution = c.child("ground").get_positive("resolution", 0.1);
  const ConfigReader wfc = c.child("wfc");
  const fs::path rules = dir / wfc.get_string("tiles", "tiles.yaml");
  f.tiles = TileSet::load(rules);
  std::map<std::string, double> weights;
  const ConfigReader wr = wfc.child("weights");
  for (const std::string& k : wr.keys()) weights[k] = wr.get_double(k, 1.0);
  if (!weights.empty()) f.tiles.set_weights(weights, wr.where("weights"));
  f.wfc.max_restarts = static_cast<int>(wfc.get_int("max_restarts", f.wfc.max_restarts));
  f.placement = PlacementConfig::from_config(c.child("placement"));
  const double tiles_x = f.size.x() / f.tiles.tile_size, tiles_y = f.size.y() / f.tiles.tile_size;
  if (std::abs(tiles_x - std::round(tiles_x)) > 1e-9 || std::abs(tiles_y - std::round(tiles_y)) > 1e-9) {
    c.fail("size", "a whole number of tiles of " + std::to_string(f.tiles.tile_size) + " m");
  }
  return f;
}

FamilyConfig FamilyConfig::load(const fs::path& path) {
  const ConfigReader c = ConfigReader::load(path);
  FamilyConfig f = from_config(c, path.parent_path());
  c.check_unknown();
  f.source = path;
  return f;
}

std::vector<std::string> list_families() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(config_dir() / "worlds", ec)) {
    if (e.path().extension() != ".yaml" || e.path().stem() == "tiles") continue;
    names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

FamilyConfig load_family(const std::string& name) {
  const auto names = list_families();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    throw UsageError("unknown family '" + name + "' (known: " + known + ")");
  }
  return FamilyConfig::load(config_dir() / "worlds" / (name + ".yaml"));
}

WfcResult generate_tiles(const FamilyConfig& f, uint64_t seed) {
  const int tx = static_cast<int>(std::lround(f.size.x() / f.tiles.tile_size));
  const int ty = static_cast<int>(std::lround(f.size.y() / f.tiles.tile_size));
  return wfc_solve(f.tiles, tx, ty, derive_seed(seed, 1), f.wfc);
}

namespace {

// a smooth bump field that vanishes on the tile border, so rough tiles join
// flat ones without a step
void add_rough(World& w, const TileGeometry& g, double x0, double y0, double size, Rng& rng) {
  constexpr int kWaves = 3;
  double kx[kWaves], ky[kWaves], phase[kWaves];
  for (int k = 0; k < kWaves; ++k) {
    const double dir = rng.uniform(0, kPi);
    const double wl = g.wavelength * rng.uniform(0.7, 1.3);
    kx[k] = 2 * kPi / wl * std::cos(dir);
    ky[k] = 2 * kPi / wl * std::sin(dir);
    phase[k] = rng.uniform(0, 2 * kPi);
  }
  const double res = w.ground.resolution;
  const int ix0 = static_cast<int>(std::floor(x0 / res)), iy0 = static_cast<int>(std::floor(y0 / res));
  const int n = static_cast<int>(std::lround(size / res));
  for (int iy = iy0; iy < std::min(iy0 + n, w.ground.ny); ++iy) {
    for (int ix = ix0; ix < std::min(ix0 + n, w.ground.nx); ++ix) {
      const double x = (ix + 0.5) * res, y = (iy + 0.5) * res;
      const double u = (x - x0) / size, v = (y - y0) / size;
      const double window = std::pow(std::sin(kPi * u) * std::sin(kPi * v), 2);
      double z = 0;
      for (int k = 0; k < kWaves; ++k) z += std::sin(kx[k] * x + ky[k] * y + phase[k]);
      // heights are kept to 0.1 mm, which keeps the file short and exact
      const double h = g.amplitude * window * (0.5 + 0.5 * z / kWaves);
      w.ground.at(ix, iy) = static_cast<float>(std::round(h * 1e4) / 1e4);
    }
  }
}

}  // namespace

World generate_world(const FamilyConfig& f, uint64_t seed, int attempt) {
  World w = make_flat_world(f.size, f.ground_resolution);
  w.family = f.name;
  w.seed = seed;
  w.attempt = attempt;
  const WfcResult tiles = generate_tiles(f, seed);
  const double s = f.tiles.tile_size;
  Rng ground_rng(seed, 2);
  for (int ty = 0; ty < tiles.ny; ++ty) {
    for (int tx = 0; tx < tiles.nx; ++tx) {
      const TileGeometry& g = f.tiles.variants[tiles.at(tx, ty)].geometry;
      const double x0 = tx * s, y0 = ty * s;
      if (g.type == TileGeometry::Type::kRough) add_rough(w, g, x0, y0, s, ground_rng);
      if (g.type == TileGeometry::Type::kObstructed) {
        for (const auto& b : g.blocks) {
          Box box;
          box.kind = BoxKind::kTile;
          box.center = {x0 + 0.5 * (b[0] + b[2]) * s, y0 + 0.5 * (b[1] + b[3]) * s,
                        0.5 * g.block_height - 0.025};
          box.half_extents = {0.5 * (b[2] - b[0]) * s, 0.5 * (b[3] - b[1]) * s,
                              0.5 * g.block_height + 0.025};
          w.boxes.push_back(box);
        }
      }
    }
  }
  Rng place_rng(attempt == 0 ? seed : derive_seed(seed, static_cast<uint64_t>(attempt)), 3);
  place_obstacles(w, f.placement, place_rng);
  return w;
}

}  // namespace hipan
