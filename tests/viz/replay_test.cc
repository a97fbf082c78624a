// the 3D viewer's replay.json (issue #22): the figures' colours, z from the ground, the joints
// only when every sample has them, and a folder that is written whole or not at all.
#include "hipan/viz/replay.h"

#include <gtest/gtest.h>

#include "../test_dirs.h"
#include "../test_worlds.h"
#include "hipan/core/error.h"
#include "hipan/viz/nav_figures.h"
#include "hipan/viz/world_render.h"

namespace hipan {

namespace {

ReplayScene two_runs(const World& w) {
  ReplayScene s;
  s.world = &w;
  s.family = "flat", s.world_seed = 3, s.task_id = 7;
  s.start = {1, 1, 0.5}, s.goal = {8, 8};
  s.path = {{1, 1}, {8, 8}};
  for (const char* m : {"oracle", "bug"}) {
    ReplayScene::Run r;
    r.method = m, r.tier = "body", r.outcome = "reached", r.success = true;
    for (int k = 0; k < 4; ++k) {
      TrajectorySample p;
      p.t = 0.2f * k, p.x = 1 + k, p.y = 1, p.height = 0.3f;
      r.samples.push_back(p);
    }
    s.runs.push_back(r);
  }
  return s;
}

}  // namespace

TEST(Replay, TheJsonCarriesTheFiguresColoursAndTheJointsOnlyWhenRecorded) {
  World w = make_flat_world({10, 10});
  w.boxes.push_back(testing::make_box(BoxKind::kTable, 5, 5, 0.3, 1.0, 1.0, 0.05));
  ReplayScene s = two_runs(w);
  for (auto& p : s.runs[1].samples) p.has_joints = true, p.joints[4] = 0.8f;
  s.runs[0].samples[2].has_joints = true;  // one sample alone is not a recording
  const nlohmann::json j = replay_json(s);
  EXPECT_EQ(j["format"], "hipan-replay/1");
  EXPECT_EQ(j["task"]["id"], 7);
  const std::vector<std::string> methods{"oracle", "bug"};
  const auto hex = [](const Rgb& c) {
    char b[8];
    std::snprintf(b, sizeof b, "#%02x%02x%02x", int(std::lround(c.r * 255)), int(std::lround(c.g * 255)),
                  int(std::lround(c.b * 255)));
    return std::string(b);
  };
  EXPECT_EQ(j["runs"][1]["color"], hex(method_color(methods, "bug")));
  EXPECT_NE(j["runs"][0]["color"], j["runs"][1]["color"]);
  EXPECT_EQ(j["colors"]["kinds"]["table"], hex(kind_color(BoxKind::kTable)));
  EXPECT_FALSE(j["runs"][0]["samples"].contains("joints"));
  ASSERT_TRUE(j["runs"][1]["samples"].contains("joints"));
  EXPECT_DOUBLE_EQ(j["runs"][1]["samples"]["joints"][3][4].get<double>(), 0.8);
  // z is the ground plus the height; the columns have one value per sample
  EXPECT_NEAR(j["runs"][0]["samples"]["z"][1].get<double>(), w.ground_height(2, 1) + 0.3, 1e-3);
  EXPECT_EQ(j["runs"][0]["samples"]["t"].size(), 4u);
  EXPECT_EQ(j["path"].size(), 2u);
  // one method on both tiers: two names, two colours
  ReplayScene tiers = two_runs(w);
  tiers.runs[1].method = "oracle", tiers.runs[1].tier = "physics";
  const nlohmann::json t = replay_json(tiers);
  EXPECT_EQ(t["runs"][1]["label"], "oracle (physics)");
  EXPECT_NE(t["runs"][0]["color"], t["runs"][1]["color"]);
}

TEST(Replay, AFailedWriteLeavesNoFolderAndAStrangersFolderIsKept) {
  const testing::TempDir dir("replay");
  World w = make_flat_world({10, 10});
  ReplayScene s = two_runs(w);
  const auto out = dir / "view";
  write_replay(s, out);
  for (const char* f : {"index.html", "viewer.js", "world.json", "replay.json", "vendor/three.module.js"}) {
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  }
  EXPECT_NO_THROW(write_replay(s, out));  // its own folder is replaced
  const auto other = dir / "mine";
  std::filesystem::create_directories(other);
  EXPECT_THROW(write_replay(s, other), UsageError);
  EXPECT_TRUE(std::filesystem::is_empty(other));
  // a scene without a world is refused before anything is written
  ReplayScene bad = s;
  bad.world = nullptr;
  EXPECT_THROW(write_replay(bad, dir / "bad"), Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad"));
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  }
}

}  // namespace hipan
