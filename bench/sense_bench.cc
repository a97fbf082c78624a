// google benchmarks of the sense layer: our depth renderer against embree's
// rtcIntersect1 on the same triangles, batches, and local-map crops.
#include <benchmark/benchmark.h>

#include "embree_scene.h"
#include "hipan/sense/depth_renderer.h"
#include "hipan/sense/local_maps.h"
#include "workloads.h"

namespace hipan::bench {

namespace {

struct Scene {
  FamilyConfig family = load_family("complex-2");
  World world = generate_world(family, family.benchmark_seed);
  Planner planner{world};
  CameraConfig camera;
  DepthRenderer renderer{world, camera};
  std::vector<BasePose> bases = standing_poses(planner, 32, 7);
  std::vector<CameraPose> poses;
  Scene() {
    for (const auto& b : bases) poses.push_back(camera_pose(camera, b));
  }
};

Scene& scene() {
  static Scene s;
  return s;
}

void BM_DepthFrame(benchmark::State& state) {
  Scene& s = scene();
  std::vector<float> img(s.renderer.pixels());
  size_t k = 0;
  for (auto _ : state) s.renderer.render(s.poses[k++ % s.poses.size()], img.data());
}
BENCHMARK(BM_DepthFrame)->Unit(benchmark::kMillisecond);

void BM_EmbreeFrame(benchmark::State& state) {
  Scene& s = scene();
  const EmbreeScene embree(s.renderer.mesh());
  std::vector<float> img(s.renderer.pixels());
  size_t k = 0;
  for (auto _ : state) embree.render(s.camera, s.poses[k++ % s.poses.size()], img.data());
}
BENCHMARK(BM_EmbreeFrame)->Unit(benchmark::kMillisecond);

void BM_DepthBatch32(benchmark::State& state) {
  Scene& s = scene();
  std::vector<float> out;
  for (auto _ : state) s.renderer.render_batch(s.poses, out);
}
BENCHMARK(BM_DepthBatch32)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_LocalMapCrops(benchmark::State& state) {
  Scene& s = scene();
  const LocalMapsConfig c;
  std::vector<float> m3(c.map3d_size()), m25(c.map25d_size());
  size_t k = 0;
  for (auto _ : state) {
    const BasePose& b = s.bases[k++ % s.bases.size()];
    crop_local_maps(s.planner.maps(), c, {b.position.x(), b.position.y(), b.yaw}, m3.data(), m25.data());
  }
}
BENCHMARK(BM_LocalMapCrops)->Unit(benchmark::kMicrosecond);

}  // namespace

}  // namespace hipan::bench

BENCHMARK_MAIN();
