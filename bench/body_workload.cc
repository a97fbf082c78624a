// the `body` benchmark: one high-level step of the fast body tier, with the
// high-level teacher's local maps (M_3D and M_2.5D crops), per core.
#include <nlohmann/json.hpp>

#include "hipan/body/body_model.h"
#include "hipan/sense/local_maps.h"
#include "workloads.h"

namespace hipan::bench {

using json = nlohmann::json;

BodyWorkload::BodyWorkload(int bodies) : family(load_family("complex-2")), world(generate_world(family, family.benchmark_seed)),
                                         planner(world), body_world(planner.maps(), planner.shape()),
                                         response(ResponseModel::provisional()) {
  const auto poses = standing_poses(planner, bodies, 11);
  for (const auto& p : poses) {
    this->bodies.emplace_back(body_world, response);
    this->bodies.back().reset(p.position.x(), p.position.y(), p.yaw, planner.shape().nominal());
  }
  backoff.assign(this->bodies.size(), 0);
  map3d.resize(maps.map3d_size());
  map25d.resize(maps.map25d_size());
}

void BodyWorkload::step(bool with_maps) {
  for (size_t i = 0; i < bodies.size(); ++i) {
    // a wanderer: forward with a slowly changing turn; a body that met an obstacle backs off
    // and turns for a second (so bodies keep meeting obstacles without pinning themselves)
    const double turn = std::sin(0.05 * static_cast<double>(tick) + static_cast<double>(i));
    if (backoff[i] > 0) {
      --backoff[i];
      bodies[i].step({-0.3, 0.0, 1.0, 0.30, 0.0}, rng);
    } else if (bodies[i].step({0.6, 0.0, 0.8 * turn, 0.30, 0.0}, rng)) {
      backoff[i] = 10;
    }
    if (with_maps) {
      const BodyState& s = bodies[i].state();
      crop_local_maps(planner.maps(), maps, PlanarPose{s.x, s.y, s.yaw}, map3d.data(), map25d.data());
    }
  }
  ++tick;
}

json bench_body(int repeats) {
  BodyWorkload w(64);
  const int rounds = 200;  // 64 x 200 = 12,800 steps per timed run
  const double with_maps = median_seconds([&] { for (int r = 0; r < rounds; ++r) w.step(true); }, repeats);
  const double body_only = median_seconds([&] { for (int r = 0; r < rounds; ++r) w.step(false); }, repeats);
  const double n = 64.0 * rounds;
  return {{"benchmark", "body"},
          {"family", "complex-2"},
          {"world_seed", w.family.benchmark_seed},
          {"steps_per_s", n / with_maps},
          {"body_only_steps_per_s", n / body_only},
          {"maps_us_per_step", 1e6 * (with_maps - body_only) / n},
          {"target_steps_per_s", 100000.0},
          {"threads", 1}};
}

}  // namespace hipan::bench
