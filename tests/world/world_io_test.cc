#include "hipan/world/world_io.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../test_worlds.h"
#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/world/tasks.h"
#include "../test_dirs.h"

namespace hipan {

namespace fs = std::filesystem;

namespace {

std::string load_error(const std::string& text, const fs::path& p) {
  write_file_atomic(p, text);
  try {
    load_world(p);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::string load_error(const std::string& text) {
  const testing::TempDir dir("world_io");
  return load_error(text, dir / "world.json");
}

}  // namespace

TEST(WorldIo, RoundTripKeepsEveryField) {
  const World w = testing::random_world(5);
  const testing::TempDir dir("world_io");
  const fs::path p = dir / "rt.json";
  save_world(w, p);
  const World r = load_world(p);
  EXPECT_EQ(r.family, w.family);
  EXPECT_EQ(r.seed, w.seed);
  EXPECT_EQ(r.size, w.size);
  EXPECT_EQ(r.ground.nx, w.ground.nx);
  EXPECT_EQ(r.ground.heights, w.ground.heights);
  ASSERT_EQ(r.boxes.size(), w.boxes.size());
  for (size_t i = 0; i < w.boxes.size(); ++i) {
    EXPECT_EQ(r.boxes[i].kind, w.boxes[i].kind);
    EXPECT_EQ(r.boxes[i].center, w.boxes[i].center);
    EXPECT_EQ(r.boxes[i].half_extents, w.boxes[i].half_extents);
    EXPECT_EQ(r.boxes[i].yaw, w.boxes[i].yaw);
  }
  // saving what was loaded gives the same bytes
  const fs::path p2 = dir / "rt2.json";
  save_world(r, p2);
  EXPECT_EQ(read_file(p), read_file(p2));
}

TEST(WorldIo, HandWrittenMinimalWorldLoads) {
  const std::string text = R"({"format": "hipan-world/1", "family": "mine", "seed": 3,
    "size": [2, 1], "heightfield": {"resolution": 0.5, "nx": 4, "ny": 2,
    "heights": [0, 0, 0, 0, 0, 0, 0.1, 0]},
    "boxes": [{"kind": "table", "center": [1, 0.5, 0.3], "half_extents": [0.2, 0.2, 0.02]}]})";
  const testing::TempDir dir("world_io");
  const fs::path p = dir / "minimal.json";
  EXPECT_EQ(load_error(text, p), "");
  const World w = load_world(p);
  EXPECT_EQ(w.boxes[0].kind, BoxKind::kTable);
  EXPECT_DOUBLE_EQ(w.boxes[0].yaw, 0.0);  // yaw is optional
  EXPECT_NEAR(w.ground.sample(1.75, 0.75), 0.0, 1e-9);
  EXPECT_NEAR(w.ground.sample(1.25, 0.75), 0.1, 1e-6);
}

TEST(WorldIo, BadInputNamesTheField) {
  const std::string ok_hf = R"("heightfield": {"resolution": 0.5, "nx": 1, "ny": 1, "heights": [0]})";
  auto world = [&](const std::string& size, const std::string& boxes, const std::string& fmt = "hipan-world/1") {
    return R"({"format": ")" + fmt + R"(", "family": "f", "seed": 1, "size": )" + size + ", " + ok_hf +
           R"(, "boxes": )" + boxes + "}";
  };
  EXPECT_NE(load_error(world("[0, 1]", "[]")).find("'size'"), std::string::npos);
  EXPECT_NE(load_error(world("[-1, 1]", "[]")).find("positive"), std::string::npos);
  EXPECT_NE(load_error(world("[1, 1]", "[]", "other/2")).find("'format'"), std::string::npos);
  EXPECT_NE(load_error(world("[1, 1]", R"([{"kind": "tree", "center": [0,0,0], "half_extents": [1,1,1]}])"))
                .find("boxes[0].kind"),
            std::string::npos);
  EXPECT_NE(load_error(world("[1, 1]", R"([{"kind": "wall", "center": [0,0], "half_extents": [1,1,1]}])"))
                .find("boxes[0].center"),
            std::string::npos);
  EXPECT_NE(load_error(world("[1, 1]", R"([{"kind": "wall", "center": [0,0,0], "half_extents": [1,0,1]}])"))
                .find("half_extents"),
            std::string::npos);
  EXPECT_NE(load_error(R"({"format": "hipan-world/1", "family": "f", "seed": 1, "size": [1, 1],
    "heightfield": {"resolution": 0.5, "nx": 2, "ny": 2, "heights": [0]}, "boxes": []})")
                .find("heightfield.heights"),
            std::string::npos);
  EXPECT_NE(load_error("{\"format\": ").find("malformed JSON"), std::string::npos);
  EXPECT_NE(load_error("[1, 2]").find("JSON object"), std::string::npos);
}

// issue #23's fuzzing found these: each escaped as a json library exception instead of an Error
// naming the file and the field (their inputs are in tests/fuzz/corpus/, replayed by FuzzCorpus)
TEST(WorldIo, FuzzFindingsAreRefusedNamingTheFileAndTheField) {
  // finding 1: a number no json type holds (nlohmann throws out_of_range, not parse_error)
  const std::string huge = R"({"format": "hipan-world/1", "seed": 1e99999})";
  EXPECT_NE(load_error(huge).find("malformed JSON"), std::string::npos) << load_error(huge);
  // finding 2: a task file's seed that is not a number (json::value threw type_error)
  const auto tasks_error = [](const std::string& text) {
    try {
      tasks_from_json(parse_json(text, "t.json"), "t.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string head = R"({"format": "hipan-tasks/1", )";
  EXPECT_NE(tasks_error(head + R"("seed": [], "tasks": []})").find("t.json: field 'seed'"), std::string::npos);
  EXPECT_NE(tasks_error(head + R"("world": {"family": 3}, "tasks": []})").find("'world.family'"), std::string::npos);
  EXPECT_NE(tasks_error(head + R"("world": {"seed": -1}, "tasks": []})").find("'world.seed'"), std::string::npos);
  EXPECT_NE(tasks_error(head + R"("tasks": [{"id": 99999999999, "band": [0, 5], "start": [0, 0, 0], "goal": [1, 1, 0],
    "shortest_path_m": 1.5}]})").find("'tasks[0].id'"), std::string::npos);
  EXPECT_EQ(tasks_error(head + R"("tasks": [{"id": 7, "band": [0, 5], "start": [0, 0, 0], "goal": [1, 1, 0],
    "shortest_path_m": 1.5}]})"), "");
}

TEST(WorldIo, MissingFileIsAnError) {
  EXPECT_THROW(load_world("/nonexistent/world.json"), Error);
}

}  // namespace hipan
