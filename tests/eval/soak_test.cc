// the soak test (issue #23, slow): in one process, 10^6 body-tier steps, 2 10^5 physics steps with
// resets and unstable robots, and 10^4 navigation episodes, sampling the resident set size (rss)
// as it goes. after each phase's warm-up (its first fifth) the rss may grow by at most 5 mb. the
// samples go to build/test-output/soak/rss.csv and rss.png (docs/RELIABILITY.md).
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>

#include "hipan/core/files.h"
#include "hipan/core/rng.h"
#include "hipan/eval/evaluation.h"
#include "hipan/nav/navigator.h"
#include "hipan/robot/robot_spec.h"
#include "hipan/sim/sim_batch.h"
#include "hipan/viz/plot.h"
#include "hipan/world/world.h"

namespace hipan {
namespace {

double rss_mb() {
  std::ifstream in("/proc/self/statm");
  long pages = 0, resident = 0;
  in >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

struct Phase {
  std::string name;
  std::vector<double> work, rss;  // work done (steps or episodes) and the rss then
  double warm_rss() const { return rss[rss.size() / 5]; }
  double growth() const {
    double peak = 0;
    for (size_t k = rss.size() / 5; k < rss.size(); ++k) peak = std::max(peak, rss[k] - warm_rss());
    return peak;
  }
};

// a flat 12 x 12 m world with short tasks (2-4 m) in every direction
std::unique_ptr<NavWorld> soak_world() {
  World w = make_flat_world({12, 12});
  w.family = "soak", w.seed = 9;
  TaskSet ts;
  ts.world_family = "soak", ts.world_seed = 9;
  Rng rng(9, 1);
  for (int i = 0; i < 50; ++i) {
    NavTask t;
    t.id = i;
    t.band = {2, 4};
    const double a = rng.uniform(-kPi, kPi), d = rng.uniform(2.0, 4.0);
    t.start = {6.0, 6.0, rng.uniform(-kPi, kPi)};
    t.goal = {6.0 + d * std::cos(a), 6.0 + d * std::sin(a), 0.0};
    t.shortest_path_m = d;
    ts.tasks.push_back(t);
  }
  return NavWorld::from(std::move(w), std::move(ts), PlannerConfig{});
}

TEST(Soak, MillionsOfStepsAndTenThousandEpisodesLeakNoMemory) {
  std::vector<Phase> phases;
  const auto t0 = std::chrono::steady_clock::now();
  auto world = soak_world();
  const EvalConfig config = EvalConfig::load_default();
  {  // 10^6 body-tier steps: random commands, a reset every 200 steps
    Phase p{"body-tier steps"};
    auto tier = make_tier(*world, config);
    Rng rng(1, 2);
    const Posture nominal = world->planner->shape().nominal();
    for (int64_t k = 0; k < 1000000; ++k) {
      if (k % 200 == 0) tier->reset(6, 6, rng.uniform(-kPi, kPi), nominal, static_cast<uint64_t>(k));
      const Command c{rng.uniform(-0.5, 1.0), rng.uniform(-0.3, 0.3), rng.uniform(-1.0, 1.0),
                      rng.uniform(0.15, 0.35), rng.uniform(-0.4, 0.4)};
      tier->step(c);
      if (k % 20000 == 0) p.work.push_back(static_cast<double>(k)), p.rss.push_back(rss_mb());
    }
    phases.push_back(p);
  }
  {  // 2 10^5 physics steps (robot steps): 16 robots, random actions, resets, and unstable robots
    Phase p{"physics steps"};
    const auto model = SimModel::build(&world->world);
    SimBatch sim(*model, 16, 3);
    Rng rng(3, 4);
    std::vector<float> actions(16 * kNumJoints);
    const int batches = 200000 / 16;
    for (int k = 0; k < batches; ++k) {
      for (float& a : actions) a = static_cast<float>(rng.uniform(-1.0, 1.0));
      if (k % 97 == 0) {  // an exploding robot: reset and counted, never a crash
        RobotState s;
        s.q = RobotSpec::go1().q0;
        s.position = {6, 6, 0.35};
        s.linear_velocity = {500.0, 0, 0};
        sim.set_state(k % 16, s);
      }
      sim.step(actions);
      std::vector<int> fallen;
      for (int i = 0; i < sim.size(); ++i) {
        if (sim.fell(i)) fallen.push_back(i);
      }
      if (k % 250 == 0) fallen.push_back((k / 250) % 16);  // and ordinary resets
      if (!fallen.empty()) sim.reset(fallen);
      if (k % 250 == 0) p.work.push_back(16.0 * k), p.rss.push_back(rss_mb());
    }
    std::printf("[ result ] physics: %lld instabilities reset and counted, %d exploding robots set\n",
                static_cast<long long>(sim.instabilities()), (batches + 96) / 97);
    EXPECT_GT(sim.instabilities(), batches / 97 / 2);
    phases.push_back(p);
  }
  {  // 10^4 navigation episodes: the oracle on the body tier, a fresh navigator and tier each
    Phase p{"navigation episodes"};
    NavContext ctx;
    ctx.planner = world->planner.get();
    ctx.nominal = world->planner->shape().nominal();
    int reached = 0;
    for (int k = 0; k < 10000; ++k) {
      auto nav = make_navigator("oracle", ctx);
      const EpisodeRecord r = run_episode(*world, *nav, world->tasks.tasks[k % 50], static_cast<uint64_t>(k), config);
      reached += r.success;
      if (k % 200 == 0) p.work.push_back(k), p.rss.push_back(rss_mb());
    }
    EXPECT_GT(reached, 9500);
    phases.push_back(p);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // the record: a csv and a picture of each phase's rss
  const std::filesystem::path out = std::filesystem::path(HIPAN_BINARY_DIR) / "test-output" / "soak";
  std::string csv = "phase,work,rss_mb\n";
  std::vector<Panel> panels;
  for (const Phase& p : phases) {
    Panel panel{p.name, p.name, "rss (MB)", {Series{"rss", p.work, p.rss}}};
    panels.push_back(panel);
    for (size_t k = 0; k < p.work.size(); ++k) csv += fmt::format("{},{},{:.2f}\n", p.name, p.work[k], p.rss[k]);
    std::printf("[ result ] %s: rss %.1f MB after warm-up, growth %.2f MB (bound 5)\n", p.name.c_str(), p.warm_rss(),
                p.growth());
  }
  std::printf("[ result ] the soak took %.0f s\n", seconds);
  write_file_atomic(out / "rss.csv", csv);
  write_panels_png(panels, 3, fmt::format("soak: resident memory per phase ({:.0f} s)", seconds), out / "rss.png");
  for (const Phase& p : phases) EXPECT_LE(p.growth(), 5.0) << p.name;
}

}  // namespace
}  // namespace hipan
