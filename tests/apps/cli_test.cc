// the cli from the outside: exit codes (2 usage, 1 runtime), messages, and
// no output file when a command fails.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include "../test_dirs.h"
#include "hipan/core/config.h"
#include "hipan/core/files.h"

namespace {

namespace fs = std::filesystem;

struct Result {
  int code{0};
  std::string err;
};

// ctest runs each test in its own process, maybe in parallel: one fresh folder each, removed at exit
const hipan::testing::TempDir kTmp("cli");

Result run(const std::string& args) {
  fs::create_directories(kTmp);
  const fs::path err = kTmp / "stderr.txt";
  const std::string cmd = std::string(HIPAN_BINARY_DIR) + "/bin/hipan " + args + " > " +
                          (kTmp / "stdout.txt").string() + " 2> " + err.string();
  const int status = std::system(cmd.c_str());
  std::ifstream in(err);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return {WEXITSTATUS(status), text};
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

// the first field of a csv file's row `row` (0: the header)
std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string read_first_field(const fs::path& file, int row) {
  std::ifstream in(file);
  std::string line;
  for (int k = 0; k <= row; ++k) std::getline(in, line);
  return line.substr(0, line.find(','));
}

class Cli : public ::testing::Test {
 protected:
  static void TearDownTestSuite() { fs::remove_all(kTmp); }
  void SetUp() override {
    fs::create_directories(kTmp);
    world_ = (kTmp / "w.json").string();
    ASSERT_EQ(run("world generate --family complex-1 --seed 4 --out " + world_).code, 0);
  }
  std::string world_;
};

TEST_F(Cli, HelpOnEverySubcommand) {
  for (const char* sub : {"", "world", "world generate", "world tasks", "world render", "world info",
                          "plan", "sense", "sense depth", "sense maps", "sense preprocess", "sim",
                          "sim stand", "sim trot", "world export-mjcf", "bench", "eval", "eval nav", "eval compare",
                          "eval reward-margin", "figure", "launch",
                          "figure trajectories", "figure collisions", "view"}) {
    EXPECT_EQ(run(std::string(sub) + " --help").code, 0) << sub;
  }
}

TEST_F(Cli, UsageErrorsExitTwoAndNameTheProblem) {
  const fs::path out = kTmp / "never.json";
  fs::remove(out);
  Result r = run("world generate --family forest --seed 1 --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown family 'forest'"), std::string::npos);
  r = run("world generate --family room --out " + out.string());
  EXPECT_EQ(r.code, 2);
  r = run("world generate --family room --seed 1 --size 0,20 --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--size"), std::string::npos);
  r = run("plan " + world_ + " --from 25,3 --to 1,1 --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("outside the map"), std::string::npos);
  r = run("plan " + world_ + " --from '1;1' --to 2,3 --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--from"), std::string::npos);
  r = run("world tasks " + world_ + " --per-band 0 --out " + out.string());
  EXPECT_EQ(r.code, 2);
  r = run("bench nothing");
  EXPECT_EQ(r.code, 2);
  r = run("bench world --tier physics");  // only the navigation benchmark has a tier
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--tier"), std::string::npos) << r.err;
  r = run("bench navigation --tier mars");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--tier"), std::string::npos) << r.err;
  const fs::path src(HIPAN_SOURCE_DIR);
  r = run("eval reward-margin --policy " + (src / "models/lowlevel/teacher.safetensors").string() + " --config " +
          (src / "configs/train/navigation-teacher.yaml").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("not a low-level training config"), std::string::npos);
  r = run("world tasks " + world_ + " --out /proc/nope/tasks.json");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("not writable"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, TheBenchmarksRunWithTheThreadPoolsIdleWorkersAsleepUnlessTheUserChose) {
  // main.cc runs train and bench again with OMP_WAIT_POLICY=PASSIVE and OPENBLAS_THREAD_TIMEOUT=4
  // (hipan/rl/blas_check.h); a value the user set is kept. the bench's json says which ones its
  // figures ran under
  const auto settings_of = [](const std::string& env) {
    const fs::path out = kTmp / "bench.json";
    const std::string cmd = "env " + env + " " + std::string(HIPAN_BINARY_DIR) +
                            "/bin/hipan bench world --repeats 1 --json > " + out.string();
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::ifstream in(out);
    std::string line;
    std::getline(in, line);
    std::string both;
    for (const std::string key : {"\"omp_wait_policy\":\"", "\"openblas_thread_timeout\":\""}) {
      const auto at = line.find(key);
      if (at == std::string::npos) return std::string("(no ") + key + " in: " + line + ")";
      const auto from = at + key.size();
      both += (both.empty() ? "" : " ") + line.substr(from, line.find('"', from) - from);
    }
    return both;
  };
  EXPECT_EQ(settings_of("-u OMP_WAIT_POLICY -u OPENBLAS_THREAD_TIMEOUT"), "PASSIVE 4");
  EXPECT_EQ(settings_of("OMP_WAIT_POLICY=ACTIVE OPENBLAS_THREAD_TIMEOUT=28"), "ACTIVE 28");
  EXPECT_EQ(settings_of("-u OPENBLAS_THREAD_TIMEOUT OMP_WAIT_POLICY=ACTIVE"), "ACTIVE 4");
  EXPECT_EQ(settings_of("-u OMP_WAIT_POLICY OPENBLAS_THREAD_TIMEOUT=28"), "PASSIVE 28");
}

TEST_F(Cli, RuntimeErrorsExitOneAndNameTheFile) {
  const fs::path out = kTmp / "never.json";
  fs::remove(out);
  Result r = run("world tasks " + (kTmp / "missing.json").string() + " --out " + out.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("missing.json: no such file"), std::string::npos);
  write(kTmp / "bad.json", "{\"format\": \"hipan-world/1\", ");
  r = run("plan " + (kTmp / "bad.json").string() + " --from 1,1 --to 2,2 --out " + out.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("malformed JSON"), std::string::npos);
  write(kTmp / "bad.yaml", "family: x\nplacement: [1, 2\n");
  r = run("world generate --config " + (kTmp / "bad.yaml").string() + " --seed 1 --out " + out.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("malformed YAML"), std::string::npos);
  // tile rules that cannot be satisfied
  write(kTmp / "tiles.yaml", "tiles:\n  - {name: a, sockets: [ab, ab, ab, ab], geometry: {type: flat}}\n");
  write(kTmp / "fam.yaml", "family: broken\nwfc: {tiles: tiles.yaml, max_restarts: 2}\n");
  r = run("world generate --config " + (kTmp / "fam.yaml").string() + " --seed 1 --out " + out.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("could not be satisfied"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, TasksFromAnotherWorldAreRefused) {
  const std::string other = (kTmp / "other.json").string();
  ASSERT_EQ(run("world generate --family room --seed 4 --out " + other).code, 0);
  const std::string tasks = (kTmp / "tasks.json").string();
  ASSERT_EQ(run("world tasks " + other + " --per-band 2 --out " + tasks).code, 0);
  const Result r = run("world render " + world_ + " --tasks " + tasks + " --out " + (kTmp / "x.png").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("belong"), std::string::npos);
}

TEST_F(Cli, SenseRefusesBadPosesAndRawSizes) {
  const fs::path out = kTmp / "never.png";
  fs::remove(out);
  Result r = run("sense depth " + world_ + " --base 25,3,0.3,0,0,0 --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("outside the map"), std::string::npos);
  r = run("sense depth " + world_ + " --base 5,3,nan,0,0,0 --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("finite"), std::string::npos);
  r = run("sense maps " + world_ + " --base 5,3,0.3 --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("6 numbers"), std::string::npos);
  write(kTmp / "raw.u16", std::string(100, '\0'));
  r = run("sense preprocess " + (kTmp / "raw.u16").string() + " --width 10 --height 10 --out " + out.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("200 bytes"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, SenseWritesDepthAndMaps) {
  const fs::path png = kTmp / "d.png", raw = kTmp / "d.f32", maps = kTmp / "m.png", m3 = kTmp / "m3.f32";
  ASSERT_EQ(run("sense depth " + world_ + " --base 10,10,0.3,0,0,0.4 --out " + png.string() +
                " --raw " + raw.string() + " --augment 3").code, 0);
  EXPECT_EQ(fs::file_size(raw), 320u * 180u * 4u);
  ASSERT_EQ(run("sense maps " + world_ + " --base 10,10,0.3,0,0,0.4 --out " + maps.string() +
                " --raw-3d " + m3.string()).code, 0);
  EXPECT_EQ(fs::file_size(m3), 14u * 11u * 11u * 4u);
  // the raw metres, preprocessed as a sensor image would be, give a policy image
  ASSERT_EQ(run("sense preprocess " + raw.string() + " --width 320 --height 180 --format f32 --out " +
                (kTmp / "p.png").string()).code, 0);
}

TEST_F(Cli, SimStandsAndExportsAScene) {
  const fs::path traj = kTmp / "traj.csv";
  Result r = run("sim stand --seconds 2 --json --trajectory " + traj.string());
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(kTmp / "stdout.txt");
  std::string out((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(out.find("\"base_height_mean\""), std::string::npos);
  EXPECT_NE(out.find("\"falls\":0"), std::string::npos);
  EXPECT_GT(fs::file_size(traj), 1000u);
  r = run("sim stand --dr moon --seconds 1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown domain-randomisation preset 'moon'"), std::string::npos);
  // the open-loop trot walks forward (docs/simulation.md: 0.49 m/s at 0.5); a malformed command is a usage error
  r = run("sim trot --cmd 0.5,0,0 --seconds 3 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream tin(kTmp / "stdout.txt");
  const nlohmann::json trot = nlohmann::json::parse(tin);
  EXPECT_GT(trot.at("forward_velocity").get<double>(), 0.25);
  EXPECT_EQ(trot.at("falls").get<int>(), 0);
  r = run("sim trot --cmd 0.5,0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--cmd: expected vx,vy,wz"), std::string::npos);
  const fs::path scene = kTmp / "scene.xml";
  ASSERT_EQ(run("world export-mjcf " + world_ + " --out " + scene.string()).code, 0);
  EXPECT_TRUE(fs::exists(kTmp / "scene.terrain.bin"));
}

TEST_F(Cli, PlanAndRenderWriteTheirFiles) {
  const fs::path path = kTmp / "path.json", png = kTmp / "w.png";
  fs::remove(path);
  const Result r = run("plan " + world_ + " --from 1,1 --to 1,1.5 --out " + path.string());
  if (r.code == 0) {
    EXPECT_TRUE(fs::exists(path));
  } else {
    EXPECT_EQ(r.code, 2) << r.err;  // (1, 1) may sit inside a tile block in this world
  }
  EXPECT_EQ(run("world render " + world_ + " --gvd --out " + png.string()).code, 0);
  EXPECT_GT(fs::file_size(png), 10000u);
}

}  // namespace

namespace {

TEST_F(Cli, EvalNavRefusesBadInputClearly) {
  const std::string out = (kTmp / "eval").string();
  Result r = run("eval nav --method teleport --family corridor --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown method 'teleport'"), std::string::npos) << r.err;
  r = run("eval nav --method bug --family swamp --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown family 'swamp'"), std::string::npos) << r.err;
  // the tiers' input: each refused before anything is written
  r = run("eval nav --method oracle --family corridor --tier warp --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown tier 'warp' (known: body, physics)"), std::string::npos) << r.err;
  r = run("eval nav --method oracle --family corridor --tier physics --dr storm --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown preset 'storm'"), std::string::npos) << r.err;
  const std::string teacher = (fs::path(HIPAN_SOURCE_DIR) / "models" / "lowlevel" / "teacher.safetensors").string();
  r = run("eval nav --method oracle --family corridor --tier physics --low-level " + teacher + " --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("not a low-level student"), std::string::npos) << r.err;
  r = run("eval nav --method oracle --family corridor --tier physics --low-level " + (kTmp / "none.safetensors").string() +
          " --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no such low-level policy file"), std::string::npos) << r.err;
  // the student's method with the teacher's file, and with none where it should be (issue #21)
  const std::string high = (fs::path(HIPAN_SOURCE_DIR) / "models" / "highlevel" / "teacher.safetensors").string();
  r = run("eval nav --method hipan --policy " + high + " --family corridor --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("a high-level teacher"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--method hipan-teacher"), std::string::npos) << r.err;
  r = run("eval nav --method hipan --policy " + (kTmp / "none.safetensors").string() + " --family corridor --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // a tasks file sampled on another world
  const std::string other = (kTmp / "other.json").string(), tasks = (kTmp / "tasks.json").string();
  ASSERT_EQ(run("world generate --family complex-1 --seed 5 --out " + other).code, 0);
  ASSERT_EQ(run("world tasks " + other + " --per-band 1 --out " + tasks).code, 0);
  r = run("eval nav --method oracle --world " + world_ + " --tasks " + tasks + " --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("the tasks belong to world"), std::string::npos) << r.err;
  // an output directory that cannot be written
  write(kTmp / "file", "x");
  r = run("eval nav --method oracle --family corridor --tasks-per-band 1 --out " + (kTmp / "file" / "sub").string());
  EXPECT_NE(r.code, 0);
  EXPECT_FALSE(fs::exists(kTmp / "file" / "sub"));
}

TEST_F(Cli, EvalNavWritesItsOutputs) {
  const std::string tasks = (kTmp / "own_tasks.json").string(), out = (kTmp / "eval_ok").string();
  ASSERT_EQ(run("world tasks " + world_ + " --per-band 1 --out " + tasks).code, 0);
  const Result r = run("eval nav --method oracle --world " + world_ + " --tasks " + tasks + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"episodes.csv", "summary.json", "table.md", "trajectories/complex-1.csv"}) {
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  }
  {  // the summary says which response model the body tier ran on ("provisional" or a measured one)
    std::ifstream in(fs::path(out) / "summary.json");
    const nlohmann::json summary = nlohmann::json::parse(in);
    ASSERT_TRUE(summary.contains("response")) << summary.dump();
    EXPECT_FALSE(summary["response"].get<std::string>().empty());
    // and what ran (issue #23): the resolved arguments and every config file read, as it was
    EXPECT_EQ(summary["run"]["method"], "oracle");
    EXPECT_EQ(summary["run"]["world_file"], world_);
    bool eval_yaml = false;
    for (const auto& [path, text] : summary["inputs"].items()) eval_yaml = eval_yaml || path.find("eval.yaml") != std::string::npos;
    EXPECT_TRUE(eval_yaml) << summary["inputs"].dump();
  }
  // issue #23: the evaluation again from its record alone, with the config files as it read them
  {
    const std::string again = (kTmp / "eval_again").string();
    const Result r2 = run("eval nav --from " + out + " --out " + again);
    ASSERT_EQ(r2.code, 0) << r2.err;
    EXPECT_EQ(read_text(fs::path(out) / "episodes.csv"), read_text(fs::path(again) / "episodes.csv"));
    // the recorded eval.yaml is what runs, not today's file: a record doctored to a 0.5 s limit times out
    std::ifstream in(fs::path(out) / "summary.json");
    nlohmann::json summary = nlohmann::json::parse(in);
    for (auto& [path, text] : summary["inputs"].items()) {
      if (path.find("eval.yaml") == std::string::npos) continue;
      std::string t = text.get<std::string>();
      const size_t at = t.find("time_base:");
      ASSERT_NE(at, std::string::npos);
      t.replace(at, t.find('\n', at) - at, "time_base: 0.5\ntime_per_m: 0.0 #");
      text = t;
    }
    const fs::path doctored = kTmp / "doctored";
    fs::create_directories(doctored);
    write(doctored / "summary.json", summary.dump());
    const Result r3 = run("eval nav --from " + doctored.string() + " --out " + again);
    ASSERT_EQ(r3.code, 0) << r3.err;
    EXPECT_EQ(read_first_field(fs::path(again) / "episodes.csv", 1), "oracle");
    EXPECT_NE(read_text(fs::path(out) / "episodes.csv"), read_text(fs::path(again) / "episodes.csv"));
    // --from takes no other arguments than where to write; a changed tasks file is refused
    EXPECT_EQ(run("eval nav --from " + out + " --method bug --out " + again).code, 2);
    EXPECT_EQ(run("eval nav --from " + kTmp.path().string() + " --out " + again).code, 2);
    write(tasks, read_text(tasks) + " ");
    const Result changed = run("eval nav --from " + out + " --out " + again);
    EXPECT_EQ(changed.code, 1);
    EXPECT_NE(changed.err.find("has changed since"), std::string::npos) << changed.err;
  }
  // an evaluation folder is replaced whole; a folder of something else is refused before any episode
  fs::create_directories(kTmp / "not_eval");
  write(kTmp / "not_eval" / "notes.txt", "mine");
  const Result refused = run("eval nav --method oracle --world " + world_ + " --tasks " + tasks + " --out " +
                             (kTmp / "not_eval").string());
  EXPECT_EQ(refused.code, 2) << refused.err;
  EXPECT_TRUE(fs::exists(kTmp / "not_eval" / "notes.txt"));
  ASSERT_EQ(run("eval nav --method bug --world " + world_ + " --tasks " + tasks + " --out " + out).code, 0);
  EXPECT_EQ(read_first_field(fs::path(out) / "episodes.csv", 1), "bug");
  for (const auto& e : fs::directory_iterator(kTmp.path())) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  }
  ASSERT_EQ(run("eval nav --method oracle --world " + world_ + " --tasks " + tasks + " --out " + out).code, 0);
  EXPECT_EQ(run("figure collisions " + out + " --out " + (kTmp / "c.png").string()).code, 0);
  EXPECT_TRUE(fs::exists(kTmp / "c.png"));
  const std::string merged = (kTmp / "merged").string();
  ASSERT_EQ(run("eval compare " + out + " " + out + " --out " + merged).code, 0);
  std::ifstream table(fs::path(merged) / "table.md");
  std::string text((std::istreambuf_iterator<char>(table)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("| oracle (body) | 100.0 ± 0.0"), std::string::npos) << text;
  EXPECT_EQ(run("eval compare " + (kTmp / "nowhere").string() + " --out " + merged).code, 1);
  {  // the main job's lines (scripts/run): one per run of the task, each with its figures and outcome
    const Result ep = run("eval episode " + out + " " + out + " --task 0 --seed 0");
    ASSERT_EQ(ep.code, 0) << ep.err;
    std::istringstream lines(read_text(kTmp / "stdout.txt"));
    int n = 0;
    for (std::string line; std::getline(lines, line); ++n) {
      EXPECT_EQ(line.rfind("  oracle", 0), 0u) << line;
      for (const char* part : {" body ", "SR 100 %", "SPL ", "time ", "path ", "(shortest ", "collisions ", "(reached)"}) {
        EXPECT_NE(line.find(part), std::string::npos) << part << " in: " << line;
      }
    }
    EXPECT_EQ(n, 2);
    const Result none = run("eval episode " + out + " --task 999");
    EXPECT_EQ(none.code, 2);
    EXPECT_NE(none.err.find("no episode of task 999"), std::string::npos) << none.err;
    EXPECT_EQ(run("eval episode " + (kTmp / "nowhere").string() + " --task 0").code, 1);
  }
  // the 3D viewer's folder (issue #22; the browser test is tests/viewer/viewer_test.mjs)
  const fs::path view = kTmp / "view";
  const Result v = run("view " + out + " --world " + world_ + " --tasks " + tasks + " --out " + view.string());
  ASSERT_EQ(v.code, 0) << v.err;
  for (const char* f : {"index.html", "viewer.js", "world.json", "replay.json", "vendor/three.module.js",
                        "vendor/three.core.js", "vendor/OrbitControls.js"}) {
    EXPECT_TRUE(fs::exists(view / f)) << f;
  }
  std::ifstream rin(view / "replay.json");
  const nlohmann::json replay = nlohmann::json::parse(rin);
  EXPECT_EQ(replay["format"], "hipan-replay/1");
  ASSERT_EQ(replay["runs"].size(), 1u);
  EXPECT_EQ(replay["runs"][0]["method"], "oracle");
  EXPECT_GT(replay["runs"][0]["samples"]["t"].size(), 2u);
  EXPECT_FALSE(replay["runs"][0]["samples"].contains("joints"));  // the body tier records none
  // written again over its own earlier folder
  EXPECT_EQ(run("view " + out + " --world " + world_ + " --tasks " + tasks + " --out " + view.string()).code, 0);
}

// hipan view's bad input: a clear error, exit 2, and no output folder
TEST_F(Cli, ViewRefusesRunsWithoutTrajectoriesUnknownTasksAndMixedWorlds) {
  const std::string tasks = (kTmp / "v_tasks.json").string(), a = (kTmp / "v_a").string();
  ASSERT_EQ(run("world tasks " + world_ + " --per-band 1 --out " + tasks).code, 0);
  ASSERT_EQ(run("eval nav --method oracle --world " + world_ + " --tasks " + tasks + " --out " + a).code, 0);
  const fs::path out = kTmp / "v_out";
  const std::string where = " --world " + world_ + " --tasks " + tasks + " --out " + out.string();
  // a shipped evaluation keeps no trajectories
  const fs::path bare = kTmp / "v_bare";
  fs::create_directories(bare);
  fs::copy_file(fs::path(a) / "episodes.csv", bare / "episodes.csv");
  Result r = run("view " + bare.string() + where);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("no trajectories"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  r = run("view " + a + " --task 9999" + where);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("task 9999"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // another world of the same family: its episodes carry its seed
  const std::string other = (kTmp / "v_w5.json").string(), other_tasks = (kTmp / "v_t5.json").string();
  const std::string b = (kTmp / "v_b").string();
  ASSERT_EQ(run("world generate --family complex-1 --seed 5 --out " + other).code, 0);
  ASSERT_EQ(run("world tasks " + other + " --per-band 1 --out " + other_tasks).code, 0);
  ASSERT_EQ(run("eval nav --method bug --world " + other + " --tasks " + other_tasks + " --out " + b).code, 0);
  r = run("view " + a + " " + b + " --task 0" + where);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("different worlds"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // runs on a world and tasks of their own replay only with them: the benchmark's task 0 is elsewhere
  const std::string own = (kTmp / "v_own").string(), own_tasks = (kTmp / "v_own_tasks.json").string();
  ASSERT_EQ(run("world tasks " + world_ + " --per-band 1 --seed 7 --out " + own_tasks).code, 0);
  ASSERT_EQ(run("eval nav --method oracle --world " + world_ + " --tasks " + own_tasks + " --out " + own).code, 0);
  r = run("view " + own + " --task 0 --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--world and --tasks"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // and on the benchmark's own world, other tasks than the benchmark's are noticed by their start
  const std::string bw = (kTmp / "v_bw.json").string(), bt = (kTmp / "v_bt.json").string();
  const std::string be = (kTmp / "v_be").string();
  ASSERT_EQ(run("world generate --family corridor --benchmark --out " + bw).code, 0);
  ASSERT_EQ(run("world tasks " + bw + " --per-band 1 --seed 7 --out " + bt).code, 0);
  ASSERT_EQ(run("eval nav --method oracle --world " + bw + " --tasks " + bt + " --out " + be).code, 0);
  r = run("view " + be + " --task 0 --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("starts"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(run("view " + be + " --task 0 --world " + bw + " --tasks " + bt + " --out " + out.string()).code, 0);
  fs::remove_all(out);
  // an existing folder that is not a viewer's is not replaced
  fs::create_directories(out);
  write(out / "mine.txt", "keep");
  r = run("view " + a + where);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(fs::exists(out / "mine.txt"));
  // joints are the physics tier's
  r = run("eval nav --method oracle --family corridor --tasks-per-band 1 --record-joints --out " + (kTmp / "v_j").string());
  EXPECT_EQ(r.code, 2) << r.err;
}


// issue #23: a typo in a config is a usage error that names the file and the dotted key
TEST_F(Cli, AnUnknownConfigFieldIsAUsageError) {
  const fs::path cfg = kTmp / "sim-typo.yaml";
  write(cfg, "solver:\n  itrations: 3\ndecimation: 4\n");
  const Result r = run("sim stand --seconds 0.1 --config " + cfg.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("solver.itrations"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sim-typo.yaml"), std::string::npos) << r.err;
  const fs::path train = kTmp / "train-typo.yaml";
  write(train, "task: cartpole\nnum_envs: 4\niterations: 1\nppo:\n  epoch: 2\n");
  const Result t = run("train --config " + train.string() + " --out " + (kTmp / "typo-run").string());
  EXPECT_EQ(t.code, 2) << t.err;
  EXPECT_NE(t.err.find("ppo.epoch"), std::string::npos) << t.err;
}

// issue #23: a run records the config it ran (command-line overrides applied) and every config
// file its set-up read
TEST_F(Cli, ATrainingRunRecordsItsResolvedConfigAndItsInputs) {
  const fs::path dir = kTmp / "resolved";
  ASSERT_EQ(run("train --task cartpole --iterations 1 --seed 3 --out " + dir.string()).code, 0);
  const hipan::ConfigReader c = hipan::ConfigReader::load(dir / "config.yaml");
  EXPECT_EQ(c.get_int("seed", -1), 3);
  EXPECT_EQ(c.get_int("iterations", -1), 1);
  const hipan::ConfigReader inputs = hipan::ConfigReader::load(dir / "inputs.yaml");
  bool found = false;
  for (const std::string& k : inputs.keys()) found = found || k.find("train/cartpole.yaml") != std::string::npos;
  EXPECT_TRUE(found);
}

// --set KEY.PATH=VALUE overrides one value of the config file (a resumed phase with another
// setting, e.g. the student's physics share), and the run records it; a bad --set is a usage error
TEST_F(Cli, ATrainingRunTakesSetOverridesAndRecordsThem) {
  const fs::path dir = kTmp / "set";
  const Result r = run("train --task cartpole --iterations 1 --set ppo.epochs=2 --set ppo.network.init_std=0.5 --out " +
                       dir.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const hipan::ConfigReader c = hipan::ConfigReader::load(dir / "config.yaml");
  EXPECT_EQ(c.child("ppo").get_int("epochs", -1), 2);
  EXPECT_DOUBLE_EQ(c.child("ppo").child("network").get_double("init_std", -1), 0.5);
  EXPECT_EQ(c.child("ppo").get_int("minibatches", -1), 4);  // the file's other values stay
  const fs::path x = kTmp / "set-bad";
  EXPECT_EQ(run("train --task cartpole --iterations 1 --set ppo.epochs --out " + x.string()).code, 2);
  EXPECT_EQ(run("train --task cartpole --iterations 1 --set ppo.no_such_field=1 --out " + x.string()).code, 2);
  EXPECT_EQ(run("train --task cartpole --iterations 1 --set seed.x=1 --out " + x.string()).code, 2);
}

// issue #44: scripts/eval-heldout evaluates a teacher on held-out train worlds and tabulates them, and
// scripts/heldout-curve turns a run's snapshots into a curve against samples
TEST_F(Cli, TheHeldOutScriptsWriteTheirTablesAndCurve) {
  const fs::path src(HIPAN_SOURCE_DIR), out = kTmp / "heldout";
  fs::remove_all(out);
  const std::string env = std::string("HIPAN_BIN=") + HIPAN_BINARY_DIR + "/bin/hipan HIPAN_TASKS_PER_BAND=2 ";
  const std::string eval = env + (src / "scripts/eval-heldout").string() + " " +
                           (src / "models/highlevel/teacher.safetensors").string() + " " + out.string() + " 203 > " +
                           (kTmp / "heldout.txt").string() + " 2>&1";
  ASSERT_EQ(WEXITSTATUS(std::system(eval.c_str())), 0) << read_text(kTmp / "heldout.txt");
  const std::string table = read_text(out / "heldout.csv");
  EXPECT_NE(table.find("world,episodes,sr,spl,detour_episodes,sr_detour,circling\ntrain-203,6,"), std::string::npos) << table;
  EXPECT_NE(table.find("\nall,6,"), std::string::npos) << table;
  EXPECT_TRUE(fs::exists(out / "203" / "episodes.csv"));
  EXPECT_NE(read_text(kTmp / "heldout.txt").find("| train-203 | 6 |"), std::string::npos);
  // a run with one snapshot: its row takes the samples of the run's metrics.csv at that iteration
  const fs::path run = kTmp / "heldout-run";
  fs::create_directories(run / "snapshots" / "7");
  fs::copy_file(src / "models/highlevel/teacher.safetensors", run / "snapshots" / "7" / "policy.safetensors",
                fs::copy_options::overwrite_existing);
  write(run / "metrics.csv", "iteration,samples\n7,86016\n");
  const std::string curve = env + (src / "scripts/heldout-curve").string() + " " + run.string() + " " +
                            (kTmp / "heldout-curve").string() + " 203 > " + (kTmp / "curve.txt").string() + " 2>&1";
  ASSERT_EQ(WEXITSTATUS(std::system(curve.c_str())), 0) << read_text(kTmp / "curve.txt");
  const std::string rows = read_text(kTmp / "heldout-curve" / "metrics.csv");
  EXPECT_NE(rows.find("iteration,samples,heldout/sr,heldout/spl,heldout/sr_detour,heldout/circling\n7,86016,"),
            std::string::npos) << rows;
  EXPECT_TRUE(fs::exists(kTmp / "heldout-curve" / "curve.png"));
  EXPECT_NE(WEXITSTATUS(std::system((src / "scripts/eval-heldout").string().append(" > /dev/null 2>&1").c_str())), 0);
  // another family's held-out worlds (HIPAN_FAMILY): its first heldout_seed by default is not a
  // benchmark seed, and the rows name the family; an unknown family is refused
  const fs::path c2 = kTmp / "heldout-c2";
  fs::remove_all(c2);
  const std::string fam = "HIPAN_FAMILY=complex-2 " + env + (src / "scripts/eval-heldout").string() + " " +
                          (src / "models/highlevel/teacher.safetensors").string() + " " + c2.string() + " 4101 > " +
                          (kTmp / "heldout-c2.txt").string() + " 2>&1";
  ASSERT_EQ(WEXITSTATUS(std::system(fam.c_str())), 0) << read_text(kTmp / "heldout-c2.txt");
  EXPECT_NE(read_text(c2 / "heldout.csv").find("\ncomplex-2-4101,6,"), std::string::npos) << read_text(c2 / "heldout.csv");
  const std::string bad = "HIPAN_FAMILY=mars " + (src / "scripts/eval-heldout").string() + " x y > /dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(bad.c_str())), 2);
}

// issue #44: snapshot_interval keeps the exported policy every so many iterations, for a held-out curve
TEST_F(Cli, ATrainingRunKeepsItsSnapshots) {
  const fs::path dir = kTmp / "snapshots";
  fs::remove_all(dir);
  const Result r = run("train --task cartpole --iterations 4 --set snapshot_interval=2 --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* it : {"2", "4"}) {
    const fs::path p = dir / "snapshots" / it / "policy.safetensors";
    EXPECT_TRUE(fs::exists(p)) << p;
  }
  EXPECT_FALSE(fs::exists(dir / "snapshots" / "1"));
  EXPECT_FALSE(fs::exists(dir / "snapshots" / "3"));
  // the last one is the run's own export
  EXPECT_EQ(hipan::read_file(dir / "snapshots" / "4" / "policy.safetensors"), hipan::read_file(dir / "policy.safetensors"));
  const Result bad = run("train --task cartpole --iterations 1 --set snapshot_interval=-1 --out " + (kTmp / "snap-bad").string());
  EXPECT_EQ(bad.code, 1);  // a config value out of range, as every other: the file and the field named
  EXPECT_NE(bad.err.find("snapshot_interval"), std::string::npos) << bad.err;
}

// issue #44: r11's potential-based shaping needs the return's gamma; a run that names another is refused
// before anything is built
TEST_F(Cli, AShapingGammaOtherThanTheReturnsIsRefused) {
  const fs::path src(HIPAN_SOURCE_DIR);
  const Result r = run("train --config " + (src / "configs/train/navigation-teacher-v3.yaml").string() +
                       " --set ppo.gamma=0.995 --set env.rewards.progress_gamma=0.99 --iterations 1 --out " +
                       (kTmp / "gamma").string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("progress_gamma"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("0.995"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(kTmp / "gamma" / "checkpoint.pt"));
}

// issue #23: a run again from its record alone (train --from DIR) is the same run: the resolved
// config, the config files as it read them
TEST_F(Cli, ATrainingRunRunsAgainFromItsRecord) {
  const fs::path a = kTmp / "first", b = kTmp / "again";
  ASSERT_EQ(run("train --task cartpole --iterations 2 --seed 3 --out " + a.string()).code, 0);
  const Result r = run("train --from " + a.string() + " --out " + b.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_text(a / "config.yaml"), read_text(b / "config.yaml"));
  // every logged number but the clock's
  auto numbers = [](const fs::path& metrics) {
    std::ifstream in(metrics);
    std::string line, out;
    while (std::getline(in, line)) {
      std::stringstream ss(line);
      std::string field;
      for (int col = 0; std::getline(ss, field, ','); ++col) {
        if (col < 11 && col != 2) out += field + ",";
      }
      out += "\n";
    }
    return out;
  };
  EXPECT_EQ(numbers(a / "metrics.csv"), numbers(b / "metrics.csv"));
  EXPECT_EQ(run("train --from " + a.string() + " --task cartpole --out " + (kTmp / "x").string()).code, 2);
  EXPECT_EQ(run("train --from " + kTmp.path().string() + " --out " + (kTmp / "x").string()).code, 2);
}

// issue #23: a training run killed (SIGKILL) at random moments, during roll-outs, updates and
// checkpoint writes, resumes from its last complete checkpoint every time, losing at most one
// checkpoint interval, and its checkpoint and export always load
TEST(Kill, ATrainingRunKilledAtRandomMomentsResumesEveryTime) {
  const fs::path dir = kTmp / "killed";
  const fs::path cfg = kTmp / "kill.yaml";
  fs::create_directories(kTmp);
  write(cfg, "task: cartpole\nnum_envs: 16\niterations: 100000\nseed: 1\nsave_interval: 2\ntorch_threads: 1\n");
  const std::string hipan = std::string(HIPAN_BINARY_DIR) + "/bin/hipan";
  auto iterations_in_metrics = [&] {
    std::ifstream in(dir / "metrics.csv");
    std::string line;
    int rows = -1;  // the header
    while (std::getline(in, line)) ++rows;
    return rows;
  };
  int kills = 0;
  for (int delay_ms : {900, 1300, 700, 1700, 1100}) {
    const bool resume = fs::exists(dir / "checkpoint.pt");
    const int done = resume ? iterations_in_metrics() : 0;
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const std::string log = (kTmp / "kill.log").string();
      freopen(log.c_str(), "a", stdout);
      freopen(log.c_str(), "a", stderr);
      if (resume) {
        execl(hipan.c_str(), "hipan", "train", "--config", cfg.c_str(), "--out", dir.c_str(), "--resume", nullptr);
      } else {
        execl(hipan.c_str(), "hipan", "train", "--config", cfg.c_str(), "--out", dir.c_str(), nullptr);
      }
      _exit(127);
    }
    // the moment counts from the run's first new row: on a loaded machine (a training run beside the
    // suite) starting libtorch alone took longer than the delays, and no attempt reached a checkpoint
    for (int waited = 0; waited < 600 && iterations_in_metrics() <= done; ++waited) usleep(100 * 1000);
    usleep(delay_ms * 1000);
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed";
    ++kills;
    if (!fs::exists(dir / "checkpoint.pt")) continue;  // killed before its first checkpoint
    // what is there loads: the export, and the checkpoint through a resume of one more iteration
    EXPECT_EQ(run("policy info " + (dir / "policy.safetensors").string()).code, 0) << "after kill " << kills;
    const int at_kill = iterations_in_metrics();
    const Result r = run("train --config " + cfg.string() + " --out " + dir.string() + " --resume --iterations " +
                         std::to_string(at_kill + 1));
    ASSERT_EQ(r.code, 0) << "after kill " << kills << ": " << r.err;
    // it went on from a checkpoint no more than one interval (2 iterations) behind the kill
    const size_t at = r.err.find("at iteration ");
    ASSERT_NE(at, std::string::npos) << r.err;
    const int resumed = std::stoi(r.err.substr(at + 13));
    EXPECT_GE(resumed, at_kill - 2) << "after kill " << kills;
    EXPECT_GE(resumed, done - 2) << "after kill " << kills;
  }
  EXPECT_EQ(kills, 5);
  EXPECT_GT(iterations_in_metrics(), 4);
}

// issue #23: an evaluation killed (SIGKILL) at moments spread over its run leaves its folder as it
// was (an earlier complete evaluation) or complete, never half-written
TEST(Kill, AnEvaluationKilledAtAnyMomentLeavesItsFolderWhole) {
  const fs::path dir = kTmp / "eval_killed";
  const std::string hipan = std::string(HIPAN_BINARY_DIR) + "/bin/hipan";
  const std::vector<std::string> args = {"hipan",    "eval", "nav", "--method", "bug", "--family", "corridor",
                                         "--tasks-per-band", "20", "--out", dir.string()};
  // a complete evaluation first, timed
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run("eval nav --method bug --family corridor --tasks-per-band 20 --out " + dir.string()).code, 0);
  const double full_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  auto whole = [&](const std::string& when) {
    // every file there, readable: the episodes, the summary with its record, the table
    EXPECT_EQ(run("eval compare " + dir.string() + " --out " + (kTmp / "eval_killed_cmp").string()).code, 0) << when;
    std::ifstream in(dir / "summary.json");
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    EXPECT_FALSE(j.is_discarded()) << when;
    EXPECT_TRUE(j.contains("run")) << when;
    EXPECT_TRUE(fs::exists(dir / "table.md")) << when;
    EXPECT_TRUE(fs::exists(dir / "trajectories" / "corridor.csv")) << when;
  };
  whole("before any kill");
  int kills = 0;
  for (double at : {0.1, 0.3, 0.5, 0.7, 0.9, 0.97}) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const std::string log = (kTmp / "eval_kill.log").string();
      freopen(log.c_str(), "a", stdout);
      freopen(log.c_str(), "a", stderr);
      std::vector<char*> argv;
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(hipan.c_str(), argv.data());
      _exit(127);
    }
    usleep(static_cast<useconds_t>(at * full_ms * 1000));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    kills += WIFSIGNALED(status);
    whole(fmt::format("after a kill at {:.0f} % of a run", 100 * at));
  }
  EXPECT_GE(kills, 3);  // the late moments may come after a run ended on its own (timings vary)
  // strays beside it (a killed run's .tmp- folder) do not stop the next run
  ASSERT_EQ(run("eval nav --method oracle --family corridor --tasks-per-band 20 --out " + dir.string()).code, 0);
  std::ifstream e(dir / "episodes.csv");
  std::string header, row;
  std::getline(e, header), std::getline(e, row);
  EXPECT_EQ(row.substr(0, row.find(',')), "oracle");
}

}  // namespace
