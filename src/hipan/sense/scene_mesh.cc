#include "hipan/sense/scene_mesh.h"

#include <algorithm>

namespace hipan {

std::array<Triangle, 12> box_triangles(const Box& b) {
  std::array<Vec3, 8> v;
  const Mat3 r = rotation_xyz(0, 0, b.yaw);
  for (int i = 0; i < 8; ++i) {
    const Vec3 local((i & 1 ? 1 : -1) * b.half_extents.x(), (i & 2 ? 1 : -1) * b.half_extents.y(),
                     (i & 4 ? 1 : -1) * b.half_extents.z());
    v[i] = b.center + r * local;
  }
  // faces as quads of corner indices (bit 0 = +x, bit 1 = +y, bit 2 = +z), counter-clockwise from outside
  constexpr int kFaces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::array<Triangle, 12> out;
  for (int f = 0; f < 6; ++f) {
    out[2 * f] = {v[kFaces[f][0]], v[kFaces[f][1]], v[kFaces[f][2]]};
    out[2 * f + 1] = {v[kFaces[f][0]], v[kFaces[f][2]], v[kFaces[f][3]]};
  }
  return out;
}

namespace {

void fit_bounds(MeshChunk& c) {
  c.lo = Vec3::Constant(1e18);
  c.hi = Vec3::Constant(-1e18);
  for (const Triangle& t : c.triangles) {
    for (const Vec3& p : t) {
      c.lo = c.lo.cwiseMin(p);
      c.hi = c.hi.cwiseMax(p);
    }
  }
}

}  // namespace

SceneMesh SceneMesh::build(const World& w, int chunk_quads, bool merge_flat) {
  SceneMesh mesh;
  // vertex lines: the world's edge, then every cell centre, then the far edge
  const Heightfield& hf = w.ground;
  std::vector<double> xs = {0.0}, ys = {0.0};
  for (int i = 0; i < hf.nx; ++i) xs.push_back((i + 0.5) * hf.resolution);
  for (int i = 0; i < hf.ny; ++i) ys.push_back((i + 0.5) * hf.resolution);
  xs.push_back(std::max(w.size.x(), xs.back()));
  ys.push_back(std::max(w.size.y(), ys.back()));
  const int nqx = static_cast<int>(xs.size()) - 1, nqy = static_cast<int>(ys.size()) - 1;
  auto vertex = [&](int i, int j) { return Vec3(xs[i], ys[j], w.ground_height(xs[i], ys[j])); };
  for (int cy = 0; cy < nqy; cy += chunk_quads) {
    for (int cx = 0; cx < nqx; cx += chunk_quads) {
      const int x1 = std::min(cx + chunk_quads, nqx), y1 = std::min(cy + chunk_quads, nqy);
      MeshChunk chunk;
      bool flat = merge_flat;
      const double h0 = vertex(cx, cy).z();
      for (int j = cy; j <= y1 && flat; ++j) {
        for (int i = cx; i <= x1 && flat; ++i) flat = vertex(i, j).z() == h0;
      }
      if (flat) {
        const Vec3 a = vertex(cx, cy), b = vertex(x1, cy), c = vertex(x1, y1), d = vertex(cx, y1);
        chunk.triangles = {{a, b, c}, {a, c, d}};
      } else {
        for (int j = cy; j < y1; ++j) {
          for (int i = cx; i < x1; ++i) {
            const Vec3 a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1), d = vertex(i, j + 1);
            chunk.triangles.push_back({a, b, c});
            chunk.triangles.push_back({a, c, d});
          }
        }
      }
      fit_bounds(chunk);
      mesh.chunks.push_back(std::move(chunk));
    }
  }
  for (const Box& b : w.boxes) {
    MeshChunk chunk;
    const auto tris = box_triangles(b);
    chunk.triangles.assign(tris.begin(), tris.end());
    fit_bounds(chunk);
    mesh.chunks.push_back(std::move(chunk));
  }
  return mesh;
}

size_t SceneMesh::triangle_count() const {
  size_t n = 0;
  for (const auto& c : chunks) n += c.triangles.size();
  return n;
}

}  // namespace hipan
