#include "hipan/sense/depth_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hipan/core/parallel.h"

namespace hipan {

DepthRenderer::DepthRenderer(const World& world, const CameraConfig& camera)
    : camera_(camera), mesh_(SceneMesh::build(world)) {
  // the longest pixel ray (a corner) reaches clip * |ray| from the camera
  const double tx = 0.5 * camera_.width / camera_.fx(), ty = 0.5 * camera_.height / camera_.fy();
  max_reach_ = camera_.clip * std::sqrt(1 + tx * tx + ty * ty);
}

void DepthRenderer::draw_triangle(const Vec3 (&cam)[3], float* depth) const {
  const double near = camera_.near;
  // clip against the near plane x >= near (sutherland-hodgman), up to 4 vertices
  Vec3 poly[4];
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    const Vec3& a = cam[i];
    const Vec3& b = cam[(i + 1) % 3];
    const bool ina = a.x() >= near, inb = b.x() >= near;
    if (ina) poly[n++] = a;
    if (ina != inb) poly[n++] = a + (b - a) * ((near - a.x()) / (b.x() - a.x()));
  }
  if (n < 3) return;
  const double fx = camera_.fx(), fy = camera_.fy();
  const double cu = 0.5 * camera_.width, cv = 0.5 * camera_.height;
  double pu[4], pv[4], inv[4];
  for (int i = 0; i < n; ++i) {
    inv[i] = 1.0 / poly[i].x();
    pu[i] = cu - fx * poly[i].y() * inv[i];
    pv[i] = cv - fy * poly[i].z() * inv[i];
  }
  const int W = camera_.width, H = camera_.height;
  // a fan of triangles over the clipped polygon
  for (int k = 1; k + 1 < n; ++k) {
    const int ia = 0, ib = k, ic = k + 1;
    const double area = (pu[ib] - pu[ia]) * (pv[ic] - pv[ia]) - (pv[ib] - pv[ia]) * (pu[ic] - pu[ia]);
    if (std::abs(area) < 1e-12) continue;
    const double umin = std::min({pu[ia], pu[ib], pu[ic]}), umax = std::max({pu[ia], pu[ib], pu[ic]});
    const double vmin = std::min({pv[ia], pv[ib], pv[ic]}), vmax = std::max({pv[ia], pv[ib], pv[ic]});
    const int i0 = std::max(0, static_cast<int>(std::ceil(umin - 0.5)));
    const int i1 = std::min(W - 1, static_cast<int>(std::floor(umax - 0.5)));
    const int j0 = std::max(0, static_cast<int>(std::ceil(vmin - 0.5)));
    const int j1 = std::min(H - 1, static_cast<int>(std::floor(vmax - 0.5)));
    if (i0 > i1 || j0 > j1) continue;
    // edge functions e_k(u, v) = A_k u + B_k v + C_k, positive inside (scaled by the area's sign)
    const double s = area > 0 ? 1.0 : -1.0;
    const int idx[3] = {ia, ib, ic};
    double A[3], B[3], C[3];
    for (int e = 0; e < 3; ++e) {
      const int p = idx[(e + 1) % 3], q = idx[(e + 2) % 3];
      A[e] = s * (pv[p] - pv[q]);
      B[e] = s * (pu[q] - pu[p]);
      C[e] = s * (pu[p] * pv[q] - pu[q] * pv[p]);
    }
    // 1/depth as an affine function of the pixel: sum_k e_k inv_k / |area|
    const double norm = 1.0 / std::abs(area);
    const double IA = (A[0] * inv[ia] + A[1] * inv[ib] + A[2] * inv[ic]) * norm;
    const double IB = (B[0] * inv[ia] + B[1] * inv[ib] + B[2] * inv[ic]) * norm;
    const double IC = (C[0] * inv[ia] + C[1] * inv[ib] + C[2] * inv[ic]) * norm;
    for (int j = j0; j <= j1; ++j) {
      const double v = j + 0.5;
      float* row = depth + static_cast<size_t>(j) * W;
      double u = i0 + 0.5;
      double e0 = A[0] * u + B[0] * v + C[0], e1 = A[1] * u + B[1] * v + C[1],
             e2 = A[2] * u + B[2] * v + C[2];
      double iz = IA * u + IB * v + IC;
      for (int i = i0; i <= i1; ++i) {
        if (e0 >= 0 && e1 >= 0 && e2 >= 0 && iz > 0) {
          const float d = static_cast<float>(1.0 / iz);
          if (d < row[i]) row[i] = d;
        }
        e0 += A[0], e1 += A[1], e2 += A[2], iz += IA;
      }
    }
  }
}

void DepthRenderer::render(const CameraPose& pose, float* depth) const {
  const int npix = pixels();
  std::fill(depth, depth + npix, std::numeric_limits<float>::infinity());
  const Mat3 rt = pose.rotation.transpose();
  const double tx = 0.5 * camera_.width / camera_.fx(), ty = 0.5 * camera_.height / camera_.fy();
  for (const MeshChunk& chunk : mesh_.chunks) {
    // skip chunks beyond reach or wholly outside one side of the view
    const Vec3 closest = pose.origin.cwiseMax(chunk.lo).cwiseMin(chunk.hi);
    if ((closest - pose.origin).norm() > max_reach_) continue;
    bool out[5] = {true, true, true, true, true};
    for (int k = 0; k < 8; ++k) {
      const Vec3 corner((k & 1) ? chunk.hi.x() : chunk.lo.x(), (k & 2) ? chunk.hi.y() : chunk.lo.y(),
                        (k & 4) ? chunk.hi.z() : chunk.lo.z());
      const Vec3 c = rt * (corner - pose.origin);
      out[0] = out[0] && c.x() < camera_.near;
      out[1] = out[1] && c.y() > tx * c.x();
      out[2] = out[2] && c.y() < -tx * c.x();
      out[3] = out[3] && c.z() > ty * c.x();
      out[4] = out[4] && c.z() < -ty * c.x();
    }
    if (out[0] || out[1] || out[2] || out[3] || out[4]) continue;
    for (const Triangle& t : chunk.triangles) {
      const Vec3 cam[3] = {rt * (t[0] - pose.origin), rt * (t[1] - pose.origin), rt * (t[2] - pose.origin)};
      if (cam[0].x() < camera_.near && cam[1].x() < camera_.near && cam[2].x() < camera_.near) continue;
      if (cam[0].x() > camera_.clip && cam[1].x() > camera_.clip && cam[2].x() > camera_.clip) continue;
      draw_triangle(cam, depth);
    }
  }
  const float clip = static_cast<float>(camera_.clip);
  for (int i = 0; i < npix; ++i) depth[i] = std::min(depth[i], clip);
}

void DepthRenderer::render_batch(const std::vector<CameraPose>& poses, std::vector<float>& depth) const {
  depth.resize(poses.size() * static_cast<size_t>(pixels()));
  parallel_for(static_cast<int64_t>(poses.size()),
               [&](int64_t i) { render(poses[i], depth.data() + i * static_cast<size_t>(pixels())); });
}

}  // namespace hipan
