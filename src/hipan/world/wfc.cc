#include "hipan/world/wfc.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "hipan/core/error.h"
#include "hipan/core/rng.h"

namespace hipan {

namespace {

std::array<double, 4> rotate_block(const std::array<double, 4>& b, int quarter_turns) {
  // a quarter turn clockwise about the tile centre maps (x, y) to (y, 1 - x)
  double x0 = b[0], y0 = b[1], x1 = b[2], y1 = b[3];
  for (int r = 0; r < quarter_turns; ++r) {
    const double nx0 = y0, nx1 = y1, ny0 = 1.0 - x1, ny1 = 1.0 - x0;
    x0 = nx0, x1 = nx1, y0 = ny0, y1 = ny1;
  }
  return {x0, y0, x1, y1};
}

TileGeometry read_geometry(const ConfigReader& g) {
  TileGeometry geom;
  const std::string type = g.get_string("type", "flat");
  if (type == "flat") {
    geom.type = TileGeometry::Type::kFlat;
  } else if (type == "rough") {
    geom.type = TileGeometry::Type::kRough;
    geom.amplitude = g.get_nonnegative("amplitude", 0.03);
    geom.wavelength = g.get_positive("wavelength", 0.5);
  } else if (type == "obstructed") {
    geom.type = TileGeometry::Type::kObstructed;
    geom.block_height = g.get_positive("height", 0.6);
    if (!g.has("blocks") || !g.node()["blocks"].IsSequence()) {
      g.fail("blocks", "a list of [x0, y0, x1, y1] in tile units");
    }
    for (const auto& b : g.node()["blocks"]) {
      std::vector<double> v;
      try {
        v = b.as<std::vector<double>>();
      } catch (const YAML::Exception&) {
        g.fail("blocks", "a list of [x0, y0, x1, y1] in tile units");
      }
      if (v.size() != 4 || !(v[0] < v[2] && v[1] < v[3]) || v[0] < 0 || v[1] < 0 || v[2] > 1 ||
          v[3] > 1) {
        g.fail("blocks", "[x0, y0, x1, y1] with 0 <= x0 < x1 <= 1 and 0 <= y0 < y1 <= 1");
      }
      geom.blocks.push_back({v[0], v[1], v[2], v[3]});
    }
  } else {
    g.fail("type", "flat, rough or obstructed");
  }
  return geom;
}

}  // namespace

TileSet TileSet::from_config(const ConfigReader& c) {
  TileSet set;
  set.tile_size = c.get_positive("tile_size", 2.0);
  for (const ConfigReader& t : c.list("tiles")) {
    TileDef def;
    def.name = t.require_string("name");
    def.weight = t.get_nonnegative("weight", 1.0);
    const auto sockets = t.get_strings("sockets", {});
    if (sockets.size() != 4) t.fail("sockets", "4 socket strings [N, E, S, W]");
    for (int d = 0; d < 4; ++d) def.sockets[d] = sockets[d];
    def.rotations.clear();
    for (double r : t.get_doubles("rotations", {0})) {
      const int deg = static_cast<int>(r);
      if (deg != r || deg % 90 != 0 || deg < 0 || deg >= 360) {
        t.fail("rotations", "a list of 0, 90, 180, 270");
      }
      def.rotations.push_back(deg / 90);
    }
    def.geometry = read_geometry(t.child("geometry"));
    set.tiles.push_back(def);
  }
  if (set.tiles.empty()) c.fail("tiles", "a non-empty list of tiles");
  set.build();
  return set;
}

TileSet TileSet::load(const std::filesystem::path& path) {
  const ConfigReader c = ConfigReader::load(path);
  TileSet t = from_config(c);
  c.check_unknown();
  return t;
}

void TileSet::set_weights(const std::map<std::string, double>& weights, const std::string& where) {
  for (const auto& entry : weights) {
    const std::string& name = entry.first;
    const double w = entry.second;
    auto it = std::find_if(tiles.begin(), tiles.end(), [&](const TileDef& t) { return t.name == name; });
    if (it == tiles.end()) throw Error(where + ": unknown tile '" + name + "'");
    if (!(w >= 0)) throw Error(where + ": weight of '" + name + "' must be non-negative");
    it->weight = w;
  }
  build();
}

void TileSet::build() {
  variants.clear();
  for (size_t i = 0; i < tiles.size(); ++i) {
    const TileDef& t = tiles[i];
    if (t.weight <= 0) continue;
    for (int r : t.rotations) {
      TileVariant v;
      v.tile = static_cast<int>(i);
      v.rotation = r;
      v.weight = t.weight / static_cast<double>(t.rotations.size());
      for (int d = 0; d < 4; ++d) v.sockets[(d + r) % 4] = t.sockets[d];
      v.geometry = t.geometry;
      for (auto& b : v.geometry.blocks) b = rotate_block(b, r);
      variants.push_back(v);
    }
  }
  if (variants.empty()) throw Error("tile rules: no tile has a positive weight");
  if (variants.size() > 64) throw Error("tile rules: at most 64 tile variants are supported");
  const size_t n = variants.size();
  for (int d = 0; d < 4; ++d) {
    compatible[d].assign(n, 0);
    for (size_t a = 0; a < n; ++a) {
      for (size_t b = 0; b < n; ++b) {
        std::string theirs = variants[b].sockets[opposite(d)];
        std::reverse(theirs.begin(), theirs.end());
        if (variants[a].sockets[d] == theirs) compatible[d][a] |= 1ULL << b;
      }
    }
  }
}

namespace {

// one attempt; returns false on contradiction
bool wfc_attempt(const TileSet& tiles, int nx, int ny, Rng& rng, std::vector<int>* out) {
  const int nv = static_cast<int>(tiles.variants.size());
  const uint64_t all = nv == 64 ? ~0ULL : ((1ULL << nv) - 1);
  const size_t ncell = static_cast<size_t>(nx) * ny;
  std::vector<uint64_t> wave(ncell, all);
  std::vector<double> weight(nv), weight_log_weight(nv);
  for (int v = 0; v < nv; ++v) {
    weight[v] = tiles.variants[v].weight;
    weight_log_weight[v] = weight[v] * std::log(weight[v]);
  }
  // a small seeded noise per cell breaks entropy ties
  std::vector<double> noise(ncell);
  for (auto& e : noise) e = 1e-6 * rng.uniform();
  std::vector<int> stack;
  stack.reserve(ncell);

  auto propagate = [&]() -> bool {
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      const int cx = c % nx, cy = c / nx;
      for (int d = 0; d < 4; ++d) {
        const int x = cx + kDx[d], y = cy + kDy[d];
        if (x < 0 || y < 0 || x >= nx || y >= ny) continue;
        uint64_t support = 0;
        for (uint64_t m = wave[c]; m; m &= m - 1) {
          support |= tiles.compatible[d][std::countr_zero(m)];
        }
        const size_t n = static_cast<size_t>(y) * nx + x;
        const uint64_t reduced = wave[n] & support;
        if (reduced == wave[n]) continue;
        if (reduced == 0) return false;
        wave[n] = reduced;
        stack.push_back(static_cast<int>(n));
      }
    }
    return true;
  };

  // the rules alone may already rule variants out (or everything, if unsatisfiable)
  for (size_t c = 0; c < ncell; ++c) stack.push_back(static_cast<int>(c));
  if (!propagate()) return false;
  for (;;) {
    // observe the undecided cell of minimum shannon entropy
    int best = -1;
    double best_entropy = 1e300;
    for (size_t c = 0; c < ncell; ++c) {
      if (std::popcount(wave[c]) <= 1) continue;
      double sw = 0, swlw = 0;
      for (uint64_t m = wave[c]; m; m &= m - 1) {
        const int v = std::countr_zero(m);
        sw += weight[v];
        swlw += weight_log_weight[v];
      }
      const double entropy = std::log(sw) - swlw / sw + noise[c];
      if (entropy < best_entropy) {
        best_entropy = entropy;
        best = static_cast<int>(c);
      }
    }
    if (best < 0) break;
    // collapse it by a weighted draw
    double total = 0;
    for (uint64_t m = wave[best]; m; m &= m - 1) total += weight[std::countr_zero(m)];
    double r = rng.uniform() * total;
    int chosen = std::countr_zero(wave[best]);
    for (uint64_t m = wave[best]; m; m &= m - 1) {
      const int v = std::countr_zero(m);
      chosen = v;
      r -= weight[v];
      if (r < 0) break;
    }
    wave[best] = 1ULL << chosen;
    stack.push_back(best);
    if (!propagate()) return false;
  }
  out->resize(ncell);
  for (size_t c = 0; c < ncell; ++c) {
    if (wave[c] == 0) return false;
    (*out)[c] = std::countr_zero(wave[c]);
  }
  return true;
}

}  // namespace

WfcResult wfc_solve(const TileSet& tiles, int nx, int ny, uint64_t seed, const WfcConfig& config) {
  require(nx > 0 && ny > 0, "wfc", "grid size must be positive");
  WfcResult result;
  result.nx = nx;
  result.ny = ny;
  for (int attempt = 0; attempt <= config.max_restarts; ++attempt) {
    Rng rng(seed, 1000 + attempt);
    if (wfc_attempt(tiles, nx, ny, rng, &result.cells)) {
      result.restarts = attempt;
      return result;
    }
  }
  throw Error("wave function collapse: the tile rules could not be satisfied on a " +
              std::to_string(nx) + "x" + std::to_string(ny) + " grid after " +
              std::to_string(config.max_restarts) +
              " restarts (check the sockets in the tile rules)");
}

bool wfc_rules_hold(const TileSet& tiles, const WfcResult& r) {
  for (int y = 0; y < r.ny; ++y) {
    for (int x = 0; x < r.nx; ++x) {
      for (int d : {kNorth, kEast}) {
        const int x2 = x + kDx[d], y2 = y + kDy[d];
        if (x2 >= r.nx || y2 >= r.ny) continue;
        if (!tiles.allowed(r.at(x, y), d, r.at(x2, y2))) return false;
      }
    }
  }
  return true;
}

}  // namespace hipan
