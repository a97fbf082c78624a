// the world as triangles, in spatial chunks: the heightfield (vertices at the
// cell centres, plus the world's edge, two triangles per quad) and twelve
// triangles per box. the depth renderer draws it; tests hand the same
// triangles to embree.
#pragma once

#include <array>
#include <vector>

#include "hipan/world/world.h"

namespace hipan {

using Triangle = std::array<Vec3, 3>;

struct MeshChunk {
  Vec3 lo{Vec3::Zero()}, hi{Vec3::Zero()};  // bounding box
  std::vector<Triangle> triangles;
};

struct SceneMesh {
  std::vector<MeshChunk> chunks;

  /// chunk_quads: heightfield quads per chunk side. merge_flat replaces a
  /// chunk whose vertices all have one height by its two corner triangles
  /// (the same surface).
  static SceneMesh build(const World& world, int chunk_quads = 10, bool merge_flat = true);
  size_t triangle_count() const;
};

/// The twelve triangles of a box, outward-facing.
std::array<Triangle, 12> box_triangles(const Box& box);

}  // namespace hipan
