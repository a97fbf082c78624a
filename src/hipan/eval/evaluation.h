// the navigation benchmark harness (SPEC §7, the paper's Table I): episodes
// of a navigator on a family's fixed benchmark world, on a dynamics tier (the
// body tier or the physics tier, tier/nav_tier.h), with SR, SPL, collisions
// and outcomes, written as episodes.csv, summary.json, table.md and compact
// trajectories. episodes run in parallel; every episode draws from its own
// stream, so results do not depend on the thread count.
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hipan/body/body_model.h"
#include "hipan/tier/body_tier.h"
#include "hipan/core/config.h"
#include "hipan/eval/diagnostics.h"
#include "hipan/tier/physics_tier.h"
#include "hipan/nav/navigator.h"
#include "hipan/plan/planner.h"
#include "hipan/sense/camera.h"
#include "hipan/sense/depth_renderer.h"
#include "hipan/sense/local_maps.h"
#include "hipan/world/tasks.h"
#include "hipan/world/world.h"

namespace hipan {

/// The files an evaluation reads its settings from, each a default under configs/ (or the shipped
/// low level's response) unless a run names its own.
struct EvalFiles {
  std::filesystem::path eval;        // configs/nav/eval.yaml: limits, the body tier, the scan camera, the physics tier
  std::filesystem::path sense;       // configs/sense.yaml: the camera's optics, the local maps
  std::filesystem::path response;    // empty: models/lowlevel/response.yaml (default_response())
  std::filesystem::path navigators;  // configs/nav/navigators.yaml: the methods' parameters
  static EvalFiles defaults();
};

struct EvalConfig {
  double time_base{30.0};     // s (SPEC Departures 4; configs/nav/eval.yaml: 30 s + 8 s per metre of l)
  double time_per_m{8.0};
  double success_radius{0.2};  // m, xy (SPEC §7)
  BodyConfig body;
  CameraConfig camera;         // the depth camera the navigators see
  LocalMapsConfig maps;
  double trajectory_hz{5.0};   // samples kept per second in trajectories/
  bool record_joints{false};   // physics tier: every step's pitch and joint positions in trajectories/
  ResponseModel response{ResponseModel::provisional()};  // the body tier's dynamics
  std::string tier{"body"};    // "body" | "physics" (tier_names())
  PhysicsTierConfig physics;   // the physics tier's low level and randomisation
  // issue #44's diagnostic: privileged sub-goals every guide_every m along the planner's path (0:
  // the final goal only, the benchmark); the next is taken within guide_radius m of the current one
  double guide_every{0}, guide_radius{1.0};
  static EvalConfig from_config(const ConfigReader& c);
  /// The planner for this low level's reach (reach_planner_config of the response's posture table).
  PlannerConfig planner() const { return reach_planner_config(response.posture); }
  std::filesystem::path navigators_file;  // the methods' parameters (NavContext::navigators_file)
  /// `files`: eval.yaml's settings, the camera's optics and the maps from sense.yaml, the response.
  static EvalConfig load(const EvalFiles& files);
  /// load(EvalFiles::defaults()).
  static EvalConfig load_default();
};

/// One benchmark world with everything episodes share read-only.
struct NavWorld {
  std::string family;
  uint64_t world_seed{0};
  World world;
  std::unique_ptr<Planner> planner;
  std::unique_ptr<BodyWorld> body;  // the body tier's shared view of the planner's maps
  TaskSet tasks;
  std::unique_ptr<DepthRenderer> renderer;  // built when a navigator needs depth
  std::unique_ptr<PhysicsWorld> physics;    // built when episodes run on the physics tier

  /// The family's world for `world_seed` and the first per_band tasks of each band of its benchmark
  /// set. `planner` plans for the low level's reach (EvalConfig::planner()), so the tasks and their
  /// l follow it.
  static std::unique_ptr<NavWorld> build(const std::string& family, uint64_t world_seed, int per_band,
                                         const PlannerConfig& planner);
  /// A given world and task set; refuses tasks made for another world.
  static std::unique_ptr<NavWorld> from(World world, TaskSet tasks, const PlannerConfig& planner);
  void ensure_renderer(const CameraConfig& camera);
  void ensure_physics(const PhysicsTierConfig& config);
};

/// A fresh tier of kind config.tier for one episode in `world` (the physics tier needs
/// world.ensure_physics first); an unknown tier is a UsageError listing the known ones.
std::unique_ptr<NavTier> make_tier(const NavWorld& world, const EvalConfig& config);

/// How an episode ended.
enum class Outcome { kReached, kTimeout, kFall };
const char* outcome_name(Outcome o);  // "reached", "timeout", "fall"

struct TrajectorySample {
  float t{0}, x{0}, y{0}, yaw{0}, height{0}, roll{0};
  uint8_t collision{0};
  // with EvalConfig::record_joints on the physics tier: the trunk's pitch and the 12 joint
  // positions (legged_gym's order, RobotSpec::joint_names), for the 3D viewer's legs
  bool has_joints{false};
  float pitch{0};
  std::array<float, 12> joints{};
};

/// One collision of an episode (a run of collided steps; issue #45): when it began, the body's
/// planar speed, height and roll on the step before it (its approach), and the largest planar shove
/// its contacts gave the body in one step (TierStep::shove_x, _y; m/s: a bump's first tenth of a
/// second, not a sustained push's sum, in which the legs push back; 0 on the body tier, whose
/// collisions carry no force).
struct CollisionRecord {
  float t{0}, speed{0}, height{0}, roll{0}, shove{0};
};

struct EpisodeRecord {
  std::string method, family, tier{"body"};
  uint64_t world_seed{0}, run_seed{0};
  int task_id{0};
  double band_lo{0}, band_hi{0};
  bool success{false}, timeout{false}, fell{false};
  std::string fall_cause;  // a fall's: TierStep::fall_cause ("" otherwise, and in files from before it)
  Outcome outcome() const { return success ? Outcome::kReached : fell ? Outcome::kFall : Outcome::kTimeout; }
  double time_s{0}, path_length_m{0}, shortest_path_m{0}, spl{0};
  double straight_m{0};                          // the start-goal distance (l / straight: the detour a task needs)
  TimeoutKind timeout_kind{TimeoutKind::kNone};  // what a time-out did in its second half
  int collisions{0};
  std::vector<CollisionRecord> collision_log;  // one per collision, in order (issue #45)
  std::vector<TrajectorySample> trajectory;
};

// --- the metrics, as pure functions ---
/// SPL of one episode: S * l / max(p, l) (Anderson et al. 2018), in [0, 1].
double episode_spl(bool success, double shortest, double travelled);
/// Collisions as rising edges of the per-step flag.
int count_collisions(const std::vector<uint8_t>& flags);

struct FamilySummary {
  std::string method, family, tier{"body"};
  int episodes{0}, seeds{0};
  double sr_mean{0}, sr_std{0};    // %, over run seeds (and worlds)
  double spl_mean{0}, spl_std{0};  // x 100
  double collisions_mean{0};       // per episode
  double fall_rate{0};             // %, episodes that ended in a fall
};
/// Per (method, tier, family): SR and SPL per run seed and world, then their mean and std.
std::vector<FamilySummary> summarize(const std::vector<EpisodeRecord>& episodes);

/// What a navigator sees each step of an episode (NavObservation), from the tier's state: the depth
/// image from the world's renderer (its camera), the local maps, the proprioception, x_m_hat, the
/// goal in the body frame (deploy's goal_in_body) and the odometry. Its buffers are sized once.
class EpisodeObserver {
 public:
  EpisodeObserver(const NavWorld& world, const NavNeeds& needs, const EvalConfig& config);
  /// The observation of `tier` now, `time` s into `task`, after the command `last`. With guide(), its
  /// goal is the current sub-goal.
  const NavObservation& observe(const NavTier& tier, const NavTask& task, double time, const Command& last);
  /// Privileged sub-goals along the planner's path every `every` m (guide_subgoals); the next is
  /// taken once the body is within `radius` m of the current one, and the last is the task's goal.
  void guide(const NavTask& task, double every, double radius);

 private:
  const NavWorld& world_;
  NavNeeds needs_;
  const EvalConfig& config_;
  std::vector<float> depth_, map3d_, map25d_;
  NavObservation obs_;
  std::vector<Vec2> subgoals_;  // empty: the task's goal
  size_t next_{0};
  double guide_radius_{1.0};
};

/// One episode of `navigator` on task `task` on `tier`; run_seed varies the noise.
EpisodeRecord run_episode(const NavWorld& world, Navigator& navigator, NavTier& tier, const NavTask& task,
                          uint64_t run_seed, const EvalConfig& config);
/// The same on a fresh tier of kind config.tier.
EpisodeRecord run_episode(const NavWorld& world, Navigator& navigator, const NavTask& task, uint64_t run_seed,
                          const EvalConfig& config);

/// Writes episodes.csv, summary.json, table.md and trajectories/ into dir: all of them into a
/// folder beside it, then renamed into place, so a killed run leaves the old folder or the new
/// one, never half of one. `dir` must not exist, be empty, or be an earlier evaluation (holding
/// episodes.csv; replaced); anything else is a UsageError. `response`: the source of the body
/// tier's response model ("provisional", or the calibrated file's). summary.json also records
/// `run` (the command and its resolved arguments) and `inputs`: every config file read, as it
/// was (ConfigReader::loaded_files; issue #23).
void write_evaluation(const std::vector<EpisodeRecord>& episodes, const std::filesystem::path& dir,
                      const std::string& response, const nlohmann::json& run = nlohmann::json::object());
/// The check write_evaluation makes of its folder, for a caller to make before the episodes run.
void require_evaluation_output(const std::filesystem::path& dir);
/// Reads a directory's episodes.csv back (trajectories are not read).
std::vector<EpisodeRecord> read_episodes(const std::filesystem::path& dir);
/// One episode as the main job prints it: method and tier, SR, SPL, time, path against the
/// shortest, collisions and the outcome.
std::string episode_line(const EpisodeRecord& e);
/// Table I's layout: methods (with their tier) x families, "SR / SPL" as mean ± std.
std::string summary_table(const std::vector<FamilySummary>& summaries);
/// Reads trajectories/<family>.csv of a run for one task (and run seed), and one method's rows
/// when `method` is given; a malformed file is an Error naming it and the row.
std::vector<TrajectorySample> read_trajectory(const std::filesystem::path& dir, const std::string& family,
                                              int task_id, uint64_t run_seed, const std::string& method = "");

}  // namespace hipan
