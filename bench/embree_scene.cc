#include "embree_scene.h"

#include <algorithm>
#include <limits>

#include "hipan/core/error.h"

namespace hipan::bench {

EmbreeScene::EmbreeScene(const SceneMesh& mesh) {
  device_ = rtcNewDevice("threads=1");
  require(device_ != nullptr, "embree", "cannot create a device");
  scene_ = rtcNewScene(device_);
  const size_t n = mesh.triangle_count();
  RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(
      rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * n));
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), n));
  size_t k = 0;
  for (const MeshChunk& chunk : mesh.chunks) {
    for (const Triangle& t : chunk.triangles) {
      for (int v = 0; v < 3; ++v) {
        vertices[9 * k + 3 * v + 0] = static_cast<float>(t[v].x());
        vertices[9 * k + 3 * v + 1] = static_cast<float>(t[v].y());
        vertices[9 * k + 3 * v + 2] = static_cast<float>(t[v].z());
        indices[3 * k + v] = static_cast<unsigned>(3 * k + v);
      }
      ++k;
    }
  }
  rtcCommitGeometry(geom);
  rtcAttachGeometry(scene_, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(scene_);
}

EmbreeScene::~EmbreeScene() {
  rtcReleaseScene(scene_);
  rtcReleaseDevice(device_);
}

void EmbreeScene::render(const CameraConfig& camera, const CameraPose& pose, float* depth) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      // the pixel's ray with unit optical-axis component: its t is the z-depth
      const Vec3 d = pose.rotation * pixel_ray(camera, u, v);
      RTCRayHit rh;
      rh.ray.org_x = static_cast<float>(pose.origin.x());
      rh.ray.org_y = static_cast<float>(pose.origin.y());
      rh.ray.org_z = static_cast<float>(pose.origin.z());
      rh.ray.dir_x = static_cast<float>(d.x());
      rh.ray.dir_y = static_cast<float>(d.y());
      rh.ray.dir_z = static_cast<float>(d.z());
      rh.ray.tnear = static_cast<float>(camera.near);
      rh.ray.tfar = static_cast<float>(camera.clip);
      rh.ray.mask = 0xFFFFFFFFu;
      rh.ray.flags = 0;
      rh.ray.time = 0;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(scene_, &context, &rh);
      depth[v * camera.width + u] = rh.hit.geomID == RTC_INVALID_GEOMETRY_ID
                                        ? static_cast<float>(camera.clip)
                                        : std::min(rh.ray.tfar, static_cast<float>(camera.clip));
    }
  }
}

}  // namespace hipan::bench
