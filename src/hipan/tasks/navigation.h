// the high-level teacher's task (SPEC §5, paper Sec. IV-B): N robots over the
// six training worlds on the body tier at 10 hz, each with its own problem
// (start, goal, the a* path over the gvd), path-guided curriculum and state
// count. the action is the command c, normalised: c = centre + half_width * a
// over the SPEC §3 ranges; |a| > 1 is clipped before the low level and
// penalised by r9. the body tier's response is randomised per episode around
// the calibrated low level's (delay, lag, gain, noise, reach). rules and
// surrogates: docs/navigation-teacher.md.
#pragma once

#include <algorithm>
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hipan/body/body_model.h"
#include "hipan/core/config.h"
#include "hipan/core/rng.h"
#include "hipan/plan/planner.h"
#include "hipan/plan/task_sampler.h"
#include "hipan/rl/vec_env.h"
#include "hipan/sense/depth_renderer.h"
#include "hipan/sense/local_maps.h"
#include "hipan/sense/sense_config.h"
#include "hipan/sense/visit_counts.h"
#include "hipan/tasks/navigation_rewards.h"
#include "hipan/tasks/path_curriculum.h"
#include "hipan/tier/nav_tier.h"
#include "hipan/tier/physics_tier.h"

namespace hipan {

/// The high-level student's observation (SPEC §5; issue #21): with it the env's actor observation is
/// navigation_student_layout and its critic observation the teacher's state, for dagger.
struct NavStudentObsConfig {
  bool enabled{false};
  int depth_height{45}, depth_width{80};  // the policy's depth input; rendered at the camera's size, then resized
  bool augment{true};                     // the §5 augmentation and the per-episode mount randomisation
  // x_m_hat is the tier's (NavTier::motion_estimate): on the body tier x_m plus the response file's
  // measured estimator error (motion_estimate), as in evaluation
  std::string sense_file;  // empty: configs/sense.yaml (the camera, the augmentation, the preprocessing)
  static NavStudentObsConfig from_config(const ConfigReader& c);
};

/// Which tier each robot runs on (issue #21: the low level embedded in the dynamics, the paper's way of
/// closing the gap between the tiers): a share of the robots runs on the physics tier, MuJoCo with the
/// low-level student in the loop, the rest on the body tier. Each robot holds one NavTier either way.
struct NavPhysicsConfig {
  double share{0};           // of the robots, spread evenly over the indices; 0: none
  int controller_batch{64};  // robots a pass of the low-level student (issue #46; 1: one at a time)
  PhysicsTierConfig tier = PhysicsTierConfig::defaults();  // low_level, dr, sim_file, ... (PhysicsTierConfig::read)
  static NavPhysicsConfig from_config(const ConfigReader& c);
};

struct NavigationConfig {
  std::string family{"train"};
  std::vector<uint64_t> world_seeds;  // empty: the family's training_seeds (SPEC §2: six worlds)
  std::vector<World> worlds;          // given worlds instead of the family's (tests, own worlds)
  // the problems of each world: the task sampler's rules (SPEC §2 bands, up to 30 m)
  std::vector<std::array<double, 2>> bands{{2, 10}, {10, 20}, {20, 30}};
  int problems_per_band{100};
  // the draw of a new problem (issue #44): a world uniformly, then its problems weighted, those
  // whose path is over detour_above times the straight line detour_weight times the rest (1: uniform)
  double detour_above{1.3}, detour_weight{1.0};
  BodyConfig body;
  std::string response_file;          // empty: models/lowlevel/response.yaml (default_response())
  double response_randomisation{0.25};  // each of delay, lag, gain, noise, reach scaled by U(1 -+ this)
  double time_base{30.0}, time_per_m{4.0};  // s: the episode's time-out (SPEC Departures 4)
  // the metres time_per_m counts: the problem's gvd path (v1-v2f), or its shortest feasible path l, as
  // the evaluation (issue #44: its time limit is the evaluation's, so an escape is not cut short)
  bool time_from_shortest{false};
  std::array<double, 2> desired_speed{0.3, 1.2};  // r3's v_des ~ U (SPEC §5)
  CommandRanges command_ranges = kCommandRanges;  // the action's mapping (SPEC §3; `command_ranges`), exported with the policy
  NavRewardConfig rewards = NavRewardConfig::paper();
  PathCurriculumConfig curriculum;
  double count_cell{0.5};             // m: the state count's xy cell
  bool count_per_problem{false};      // the count's scope: per robot and episode (false) or problem
  // ours (issue #44, a declared departure): the teacher observes its state count as a channel beside
  // M_2.5D (navigation_teacher_visits_layout), its memory of where it has been this episode
  bool visit_channel{false};
  LocalMapsConfig maps;
  // r8's surrogate ||q - q0||^2: the response file's measured posture table (its steady joint
  // deviation at the achieved h and roll) when it has one and posture_cost_measured; else the
  // estimate a_h (h - h0)^2 + a_r roll^2
  bool posture_cost_measured{true};
  double posture_cost_height{0}, posture_cost_roll{0};
  NavStudentObsConfig student;
  NavPhysicsConfig physics;
  // ours (legged_gym's noise_scales): gaussian noise on the teacher's proprioceptive slots in
  // training, drawn per step: roll, pitch (rad), the angular velocity (3, rad/s), the linear
  // velocity (3, m/s). The physics tier's trot shakes these far beyond the body tier's smooth
  // values (docs/navigation-teacher.md, "v2"); all zero: none
  std::array<double, 8> proprio_noise{};
  bool has_proprio_noise() const {
    return std::any_of(proprio_noise.begin(), proprio_noise.end(), [](double x) { return x > 0; });
  }

  static NavigationConfig from_config(const ConfigReader& c);
};

/// A training problem: start (x, y, yaw), goal, the gvd path between them and its length.
struct NavProblem {
  Vec3 start{Vec3::Zero()};
  Vec2 goal{0, 0};
  std::vector<Vec2> path;
  double length{0};
  double detour{1};  // the shortest feasible path's length l over the straight start-goal distance
  double shortest{0};  // l, m
};

/// One training world with what its robots share read-only.
struct NavTrainingWorld {
  uint64_t seed{0};
  World world;
  std::unique_ptr<Planner> planner;
  std::unique_ptr<BodyWorld> body;
  std::vector<NavProblem> problems;
  std::vector<double> draw_weights;  // cumulative, over problems (NavigationConfig::detour_weight)
  std::unique_ptr<PhysicsWorld> physics;  // with a physics share: what this world's physics-tier robots share
};

/// A response model scaled per channel by factors drawn from rng (delay, lag, gain, noise in
/// U(1 - r, 1 + r); the lowest height moved up to r of the way to nominal_height, the roll range
/// shrunk by up to r): the per-episode randomisation.
ResponseModel randomize_response(const ResponseModel& base, double r, double nominal_height, Rng& rng);

class NavigationEnv : public VecEnv {
 public:
  NavigationEnv(const NavigationConfig& config, int num_envs, uint64_t seed);

  int num_envs() const override { return static_cast<int>(robots_.size()); }
  int action_dim() const override { return kNumCommands; }
  const ObsLayout& obs_layout() const override;
  const ObsLayout& critic_layout() const override;
  void reset(const std::vector<int>& ids) override;
  void observe(float* obs, float* critic) const override;
  void step(const float* actions, StepResult& out) override;
  std::string save_state() const override;
  void load_state(const std::string& state) override;
  bool resumes_episodes() const override { return false; }
  std::map<std::string, std::string> metadata() const override;

  const NavigationConfig& config() const { return config_; }
  const std::vector<NavTrainingWorld>& worlds() const { return worlds_; }
  /// For tests: a robot's curriculum state, body and problem.
  const PathCurriculumState& curriculum(int i) const { return robots_[i].pgcl; }
  /// The state count eta of the cell robot i is in.
  int visits(int i) const;
  /// Robot i's body-tier state; refused for a physics-tier robot.
  const BodyState& body_state(int i) const;
  /// Robot i's tier, and its state there (the body tier's roll and pitch rates as wx, wy).
  const NavTier& tier(int i) const { return *robots_.at(i).tier; }
  const TierState& tier_state(int i) const { return robots_.at(i).tier->state(); }
  /// Whether robot i runs on the physics tier.
  bool on_physics(int i) const { return robots_.at(i).physics; }
  /// The robots a pass of the low-level student from now on (config physics.controller_batch; the benchmark's reference runs 1).
  void set_controller_batch(int robots) { config_.physics.controller_batch = std::max(1, robots); }
  const NavProblem& problem(int i) const;
  /// Places robot i on world w's problem p at its current level (tests, scripted checks).
  void set_problem(int i, int world, int problem);

 private:
  struct Robot {
    Rng rng;
    int world{0}, problem{0};
    PathCurriculumState pgcl;
    std::unique_ptr<NavTier> tier;  // the body tier or the physics tier (config.physics.share), per episode
    bool physics{false};
    Command c1{}, c2{};  // c_{t-1}, c_{t-2}
    double v_des{0.5};
    int step{0}, max_steps{1};
    VisitCounts visits;  // the state count over the world (and the visits channel's memory)
    // r11's geodesic potential (rewards.progress_geodesic): the cost-to-go to this problem's goal
    CostToGo potential;
    int potential_world{-1}, potential_problem{-1};
    // the student's observation: the episode's camera mount offset and its noise stream's seed
    CameraJitter jitter;
    uint64_t noise_seed{0};
  };
  /// What robot r's high-level input is written from (deploy/high_level_obs): its tier's state, c_{t-1},
  /// the observed sub-goal and the true x_m.
  HighLevelInput high_level_input(const Robot& r) const;
  /// legged_gym's noise_scales on the proprioceptive slots (config.proprio_noise), body tier only.
  void add_proprio_noise(const Robot& r, const HighLevelSlices& slices, float* out) const;
  void write_student_obs(const Robot& r, float* out) const;
  /// The step, as LocomotionEnv's: the tier's step and what it reached (state), the pure reward, the
  /// episode's end (curriculum, restart), the log.
  // a robot's step in two halves: its command and where it stood, then (once its tier has
  // stepped: the physics-tier robots together, issue #46) the step's reward inputs
  struct PreStep {
    Command command{};
    bool beyond{false};
    Vec2 observed{0, 0};  // the sub-goal it is heading for
    double before{0};     // its progress distance before the step
  };
  PreStep pre_step(int i, const float* action) const;
  NavStep step_state(int i, const PreStep& pre, const TierStep& ts);
  void end_of_step(int i, const NavStep& st, StepResult& out);
  void log_step(StepResult& out);
  void draw_problem(Robot& r);
  /// r11's distance from p: the geodesic cost-to-go to the problem's goal, or the euclidean
  /// distance to the observed sub-goal (rewards.progress_geodesic).
  double progress_distance(const Robot& r, Vec2 p, Vec2 observed) const;
  void start_episode(Robot& r);
  void write_obs(const Robot& r, float* out) const;
  void clear_counts(Robot& r) const;

  NavigationConfig config_;
  ResponseModel response_;
  SenseConfig sense_;                                     // the student's camera and augmentation
  std::vector<std::unique_ptr<DepthRenderer>> renderers_;  // per world, with the student
  ObsLayout student_layout_;
  CommandMap command_map_;  // the action's mapping, from config.command_ranges
  HighLevelSlices student_slices_;
  std::vector<NavTrainingWorld> worlds_;
  std::vector<Robot> robots_;
  const ObsLayout* teacher_layout_{nullptr};  // navigation_teacher_layout(config.visit_channel)
  // running means for the log (per step, exponential)
  std::map<std::string, double> stats_;
  struct StepLog {
    std::vector<std::array<double, kNumNavTerms>> terms;  // (num_envs) weighted reward terms
    std::vector<uint8_t> hits, ended, succeeded, fresh_problem, fell;
    std::vector<int> ended_level;
  } log_;
  std::vector<double> level_success_, level_episodes_;  // per level bucket, decayed counts
  int64_t episodes_{0}, successes_{0}, new_problems_{0};
  int physics_robots_{0};
};

std::unique_ptr<VecEnv> make_navigation(const ConfigReader& env, int num_envs, uint64_t seed);

}  // namespace hipan
