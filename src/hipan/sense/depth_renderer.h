// the depth camera's renderer. it rasterises the world's triangles with a
// z-buffer: for each triangle, 1/depth is affine in image coordinates, so the
// depth at every pixel centre is exact, the same as casting the pixel's ray
// against the triangle. chunks beyond the clip range or outside the view are
// skipped. output is z-depth in metres, clipped at the camera's clip range
// (the value a pixel with no return reads).
#pragma once

#include <vector>

#include "hipan/sense/camera.h"
#include "hipan/sense/scene_mesh.h"

namespace hipan {

class DepthRenderer {
 public:
  DepthRenderer(const World& world, const CameraConfig& camera);

  const CameraConfig& camera() const { return camera_; }
  const SceneMesh& mesh() const { return mesh_; }
  int pixels() const { return camera_.width * camera_.height; }

  /// Renders one image into depth (H x W, row-major, metres). Thread-safe.
  void render(const CameraPose& pose, float* depth) const;
  /// Renders N images (N x H x W) over the thread pool.
  void render_batch(const std::vector<CameraPose>& poses, std::vector<float>& depth) const;

 private:
  void draw_triangle(const Vec3 (&cam)[3], float* depth) const;
  CameraConfig camera_;
  SceneMesh mesh_;
  double max_reach_{0};  // the farthest a visible point can be from the camera, m
};

}  // namespace hipan
