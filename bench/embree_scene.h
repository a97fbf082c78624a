// embree (rtcIntersect1) over a world's triangle mesh: the depth renderer's
// oracle in tests and its reference in benchmarks. not used by hipan itself.
#pragma once

#include <embree3/rtcore.h>

#include "hipan/sense/camera.h"
#include "hipan/sense/scene_mesh.h"

namespace hipan::bench {

class EmbreeScene {
 public:
  explicit EmbreeScene(const SceneMesh& mesh);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  /// z-depth image (H x W, metres, clipped at camera.clip), one rtcIntersect1 per pixel.
  void render(const CameraConfig& camera, const CameraPose& pose, float* depth) const;

 private:
  RTCDevice device_{nullptr};
  RTCScene scene_{nullptr};
};

}  // namespace hipan::bench
