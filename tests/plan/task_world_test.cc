// issue #44: every family yields its tasks on every seed. A seed whose first obstacle placement
// leaves the free space too broken for the long band (Complex-2 272727, 272728 and 282828 did) is
// drawn again by generate_task_world's rule; a seed that yields at once keeps its world.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>

#include "hipan/core/error.h"
#include "hipan/plan/task_sampler.h"
#include "hipan/world/family.h"
#include "hipan/world/world_io.h"

namespace hipan {
namespace {

TEST(TaskWorld, EveryFamilyYieldsItsTasksOnARangeOfSeeds) {
  const PlannerConfig planner_config = PlannerConfig::load_default();
  const TaskSamplerConfig bands = TaskSamplerConfig::benchmark();
  std::map<std::string, std::vector<uint64_t>> seeds;
  for (const char* f : {"train", "corridor", "room", "complex-1", "complex-2"}) {
    const FamilyConfig fc = load_family(f);
    for (uint64_t k = 0; k < 3; ++k) seeds[f].push_back(fc.benchmark_seed + k);
    for (uint64_t s : {7u, 272727u}) seeds[f].push_back(s);
  }
  for (uint64_t s : {272728u, 282828u}) seeds["complex-2"].push_back(s);
  int redrawn = 0;
  for (const auto& [family, list] : seeds) {
    const FamilyConfig fc = load_family(family);
    for (uint64_t seed : list) {
      World world;
      std::unique_ptr<Planner> planner;
      TaskSet tasks;
      const int attempt = generate_task_world(fc, seed, planner_config, bands, seed, world, planner, tasks);
      EXPECT_EQ(world.attempt, attempt);
      EXPECT_EQ(world.seed, seed);
      EXPECT_EQ(tasks.tasks.size(), bands.bands.size() * static_cast<size_t>(bands.per_band)) << family << " " << seed;
      redrawn += attempt > 0;
      if (attempt == 0) {
        // the first draw is generate_world's own world: every seed that yielded before keeps it
        EXPECT_EQ(world_to_json(world).dump(), world_to_json(generate_world(fc, seed)).dump()) << family << " " << seed;
      } else {
        EXPECT_NE(world_to_json(world)["boxes"].dump(), world_to_json(generate_world(fc, seed))["boxes"].dump()) << family << " " << seed;
      }
    }
  }
  EXPECT_GE(redrawn, 3) << "the three Complex-2 seeds of issue #44 need a second draw";
}

TEST(TaskWorld, AWorldThatCannotYieldIsAnErrorNamingTheSeed) {
  FamilyConfig fc = load_family("room");
  TaskSamplerConfig bands = TaskSamplerConfig::benchmark();
  bands.bands = {{40, 50}};  // longer than the world's diagonal
  bands.max_tries = 2000;
  World world;
  std::unique_ptr<Planner> planner;
  TaskSet tasks;
  try {
    generate_task_world(fc, 5, PlannerConfig::load_default(), bands, 5, world, planner, tasks, 2);
    FAIL() << "no world yields a 40-50 m band";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("seed 5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("2 placement draws"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hipan
