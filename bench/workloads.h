// benchmark workloads, shared by `hipan bench` and the google benchmark
// binaries, so both time the same code.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "hipan/body/body_model.h"
#include "hipan/deploy/low_level_controller.h"
#include "hipan/nav/hipan_student.h"
#include "hipan/sense/sense_config.h"
#include "hipan/core/math.h"
#include "hipan/core/rng.h"
#include "hipan/sense/local_maps.h"
#include "hipan/plan/planner.h"
#include "hipan/sense/camera.h"
#include "hipan/tasks/locomotion.h"
#include "hipan/world/family.h"

namespace hipan::bench {

/// The median of v (0 when empty).
double median_of(std::vector<double> v);

/// Median wall time (s) of `repeats` runs of fn, after one warm-up run.
double median_seconds(const std::function<void()>& fn, int repeats);

/// The two far corners of the largest free region: a long path across the world.
std::pair<Vec2, Vec2> far_corners(const Planner& planner);

/// The `world` benchmark: generation, maps, traversability, gvd, paths, tasks.
nlohmann::json bench_world(int repeats);

/// Random standing base poses in a world (for sensing benchmarks).
std::vector<BasePose> standing_poses(const Planner& planner, int n, uint64_t seed);

/// The `depth` benchmark: our renderer against embree's rtcIntersect1, and crops.
nlohmann::json bench_depth(int repeats);

/// Installs a microsecond clock as mujoco's mjcb_time for one benchmark, so that mjData::timer
/// runs, and takes it out again however the benchmark ends.
struct MujocoTimers {
  MujocoTimers();
  ~MujocoTimers();
  MujocoTimers(const MujocoTimers&) = delete;
  MujocoTimers& operator=(const MujocoTimers&) = delete;
};

/// The training terrain's cell size (m) that low-level v1-v7 trained on, half of today's 0.1
/// (configs/train/locomotion-teacher.yaml): the reference of issue #18's ratio, with
/// configs/sim/reference.yaml.
constexpr double kReferenceTerrainResolution = 0.05;

/// The locomotion task's roll-out as training runs it: the teacher's terrain and commands, the
/// shipped low-level teacher's forward pass (models/lowlevel/teacher.safetensors), the given physics
/// settings; terrain_resolution > 0 replaces the config's cell size.
struct LocomotionRollout {
  LocomotionRollout(const std::filesystem::path& sim_config, int robots, uint64_t seed,
                    double terrain_resolution = 0.0);
  void step();  // one policy step of every robot
  PolicyFile policy;
  std::unique_ptr<LocomotionEnv> env;
  std::vector<float> obs, actions;
  StepResult result;
};

/// Samples (robot policy steps) per second of that roll-out, after a warm-up of steps / 4.
double locomotion_samples_per_s(const std::filesystem::path& sim_config, int robots, int steps,
                                 double terrain_resolution = 0.0);

/// The `physics` benchmark: our batched env against bare mj_step, and thread scaling.
nlohmann::json bench_physics(int repeats);

/// The `rl` benchmark: a ppo update against bare libtorch on the same networks and batch.
nlohmann::json bench_rl(int repeats);

/// The `distributed` benchmark (issue #47): the gradient all-reduce between two ranks, and the
/// teachers' training as 1 rank x 2 threads against 2 ranks x 1 thread (`repeats` alternations).
nlohmann::json bench_distributed(int repeats);

/// The body tier on complex-2: bodies wandering, optionally with the teacher's local maps.
struct BodyWorkload {
  explicit BodyWorkload(int bodies);
  void step(bool with_maps);  // one high-level step of every body
  FamilyConfig family;
  World world;
  Planner planner;
  BodyWorld body_world;
  ResponseModel response;
  LocalMapsConfig maps;
  std::vector<BodyModel> bodies;
  std::vector<float> map3d, map25d;
  std::vector<int> backoff;  // steps left backing off, per body
  Rng rng{3};
  int64_t tick{0};
};

/// The `body` benchmark: one high-level step (teacher local maps included) per core.
nlohmann::json bench_body(int repeats);

/// The `navigation` benchmark: the high-level teacher's roll-out and update, and where the time goes,
/// on the body tier or, with tier "physics", every robot in mujoco (issue #46).
nlohmann::json bench_navigation(int repeats, const std::string& tier = "body");

/// The `tier` benchmark: the oracle's episodes on the physics tier against the body tier, and where
/// the physics tier's time goes.
nlohmann::json bench_tier(int repeats);

/// The hierarchy's steps on a robot's computer, batch 1: the high-level student through the `hipan`
/// navigator (the shipped one, or an untrained one of the shipped config's shape) on a camera-sized
/// depth frame, and the shipped low-level controller.
struct OnboardWorkload {
  /// full_resolution: an untrained student over the camera's whole image (the paper's input).
  explicit OnboardWorkload(bool full_resolution = false);
  ~OnboardWorkload();
  void high_step();    // depth preprocessing and the student's forward pass
  void low_forward();  // the low-level student's forward pass alone
  void low_step();     // the controller's whole step: history, student, motion estimator, mapping
  std::filesystem::path scratch_;
  SenseConfig sense;
  std::shared_ptr<const PolicyFile> student;
  std::string student_origin;
  std::unique_ptr<HipanStudentNavigator> navigator;
  NavObservation obs;
  std::vector<float> depth;
  LowLevelController controller;
  std::array<double, kNumCommands> cmd{0.5, 0.0, 0.2, 0.3, 0.0};
  std::vector<float> o_p, offsets, student_obs;
};

/// The `onboard` benchmark: one high-level step (depth preprocessing and the student) and one
/// low-level step (the student's forward pass, the controller's step), batch 1, one core.
nlohmann::json bench_onboard(int repeats);

/// Names of the benchmarks `hipan bench` runs.
std::vector<std::string> bench_names();
/// tier: the dynamics tier of the benchmarks that have one (navigation); "" for the default.
nlohmann::json run_bench(const std::string& name, int repeats, const std::string& tier = "");

}  // namespace hipan::bench
