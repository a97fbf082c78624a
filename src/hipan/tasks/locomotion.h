// the low-level locomotion task (SPEC §4): go1s on the terrain curriculum
// track commands c = [vx, vy, wz, h, roll] from the grid-adaptive curriculum,
// under domain randomisation and pushes. the teacher's state is
// s = (o_p, c, x_m, x_d) with x_d = (randomised parameters, height scan).
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hipan/core/config.h"
#include "hipan/deploy/low_level_controller.h"
#include "hipan/rl/policy_file.h"
#include "hipan/rl/vec_env.h"
#include "hipan/sense/local_maps.h"
#include "hipan/sim/sim_batch.h"
#include "hipan/tasks/command_curriculum.h"
#include "hipan/tasks/locomotion_rewards.h"
#include "hipan/world/maps.h"
#include "hipan/world/terrain.h"

namespace hipan {

/// One step's walked distance along the commanded planar direction: the xy displacement `delta`
/// (world) projected on the command (vx, vy, body frame) turned by the base's yaw; 0 for a
/// standing command.
double progress_along_command(Vec2 delta, double yaw, double vx, double vy);

struct LocomotionConfig {
  TerrainConfig terrain;
  bool flat{false};                 // a flat 30 x 30 m ground instead of the terrain grid
  // a given world instead of either (the scenarios of `eval locomotion --scenarios`: flat ground
  // with walls and bars): one tile, no terrain curriculum; robots spawn where set_spawn_pose puts them
  std::shared_ptr<const World> world;
  bool pushes{true};                // false: the preset's pushes off (its push_interval 0)
  CurriculumConfig commands;
  bool command_curriculum{true};    // false: commands uniform over the full ranges (commands.range)
  double standing_share{0.0};       // this share of new commands stands: vx = vy = wz = 0, the posture
                                    // kept (Isaac Lab's rel_standing_envs; docs/history/training-log.md, "v7")
  LocoRewardConfig rewards = LocoRewardConfig::paper();
  std::string dr_preset{"train"};   // a preset of dr_file
  std::filesystem::path dr_file;    // the randomisation presets; empty: configs/sim/domain_randomization.yaml
  double episode_s{20.0};           // legged_gym's episode length
  double resample_s{10.0};          // commands are redrawn this often
  double min_period_s{2.0};         // shorter command periods are not scored by the curriculum
  bool terrain_curriculum{true};
  /// What the terrain promotion counts as walked (env.terrain.progress):
  ///  - "path" (v1-v8f): the base's xy path length, every step's displacement, sway included, so
  ///    a robot trotting in place under a slow command can be promoted;
  ///  - "along_command": each step's displacement along the commanded planar direction (in the
  ///    world, by the base's yaw): sway and walking the wrong way count nothing or less.
  enum class Progress { kPath, kAlongCommand };  // read once: the step tests it per robot
  Progress terrain_progress{Progress::kPath};
  int max_init_level{1};
  double spawn_jitter{0.5};         // m, uniform around the tile centre
  double action_clip{10.0};         // |a| bound before the pd targets (legged_gym clips at 100)
  double target_margin{0.1};        // rad: pd targets stay this far inside the joint range (< 0: no
                                    // bound); the gait's calf fold on a crouch drove the calves into
                                    // their stops (docs/history/training-log.md, "v6")
  uint64_t terrain_seed{1};
  std::string command_ranges_from;  // a policy file: commands uniform over the ranges its curriculum
                                    // reached (the student's dagger), no command curriculum
  GaitPrior gait;                   // off by default: the paper's a = Delta q (deploy/low_level_controller.h)
  int student_history{0};           // > 0: the actor sees the student's o = [o_p^H, c] (SPEC §4) and
                                    // the critic slot carries the teacher's state s
  bool random_initial_age{false};   // the first episodes start at random ages (rsl_rl's
                                    // init_at_random_ep_len), so that a start or a resume does not
                                    // end every episode at once (docs/history/training-log.md, "v7": the dips)
  // the teacher's height scan x_d: the ground only (legged_gym's measured heights of its terrain;
  // issue #45: the boxes' tops were steps to it, and the student cannot see a wall either), or the
  // surface, the boxes' tops included (v1-v8k; their terrain had no boxes, so both agree there)
  bool scan_boxes{false};
  std::filesystem::path sim_config; // the physics settings; empty: configs/sim/sim.yaml (the bench's
                                    // reference: configs/sim/reference.yaml)

  static LocomotionConfig from_config(const ConfigReader& env);
};

/// Per channel [lo, hi]: the ranges a policy's curriculum reached (its "command_ranges" metadata),
/// or the paper's full ranges when the file has none.
std::array<std::array<double, 2>, kNumCommands> policy_command_ranges(const PolicyFile& policy);

/// The teacher's state layout: proprioception (57), command (5), motion (5), domain (18), height_scan (187).
ObsLayout locomotion_teacher_layout(const LocalMapsConfig& maps = {});
/// The student's observation: proprioception_history (H x 57, newest first: o_p(t), o_p(t-1), ...),
/// command (5).
ObsLayout locomotion_student_layout(int history);
/// H of a student layout (the history slice's frames); 0 for any other layout.
int locomotion_student_history(const ObsLayout& layout);

/// The left-right mirror of a locomotion layout's vector (teacher or student): legs swapped (FL-FR,
/// RL-RR), hip angles, lateral and yaw quantities and the roll negated, the height scan flipped
/// across the body's x axis. Throws Error on a slice it does not know.
SignedPermutation locomotion_mirror(const ObsLayout& layout, const LocalMapsConfig& maps = {});
/// The mirror of a 12-joint vector (q, q-dot, actions): legs swapped, the hips negated.
SignedPermutation joint_mirror();

class LocomotionEnv : public VecEnv {
 public:
  LocomotionEnv(const LocomotionConfig& config, int num_envs, uint64_t seed);
  ~LocomotionEnv() override;

  int num_envs() const override { return sim_->size(); }
  /// The policy step (s): the physics' decimation times its timestep.
  double dt() const { return config_.rewards.dt; }
  int action_dim() const override { return kNumJoints; }
  const ObsLayout& obs_layout() const override { return config_.student_history > 0 ? student_layout_ : layout_; }
  /// The teacher's state s: the actor's layout for the teacher, the critic's for the student.
  const ObsLayout& critic_layout() const override { return layout_; }
  void reset(const std::vector<int>& ids) override;
  void observe(float* obs, float* critic) const override;
  void step(const float* actions, StepResult& out) override;
  std::string save_state() const override;
  void load_state(const std::string& state) override;
  bool resumes_episodes() const override { return false; }  // mujoco's state is not checkpointed
  Symmetry symmetry() const override;
  /// The steps the robot's episode has run (tests).
  int episode_age(int id) const { return robots_[id].steps; }
  std::map<std::string, std::string> metadata() const override;

  // --- for evaluation and tools ---
  /// Holds this command until released (no resampling); nullopt returns the robot to the curriculum.
  void hold_command(int id, const std::optional<std::array<double, kNumCommands>>& command);
  const std::array<double, kNumCommands>& command(int id) const { return robots_[id].cmd; }
  /// The five tracked quantities now: body vx, vy, wz, height above ground, world roll.
  std::array<double, kNumCommands> achieved(int id) const;
  SimBatch& sim() { return *sim_; }
  const SimBatch& sim() const { return *sim_; }
  const CommandCurriculum& curriculum() const { return curriculum_; }
  const Terrain& terrain() const { return terrain_; }
  int level(int id) const { return robots_[id].level; }
  int column(int id) const { return robots_[id].column; }
  /// Per-episode counts since construction.
  int64_t episodes() const { return episodes_; }
  int64_t falls() const { return falls_; }
  /// Why robot `id` fell in the last step (kNone if it did not): read before its reset cleared it.
  FallCause last_fall_cause(int id) const { return fall_causes_[id]; }
  /// Moves robot `id` to a spawn on tile (level, column) and resets it.
  void place(int id, int level, int column);
  /// Robot `id`'s spawn from now on: (x, y) on the ground, heading yaw (no jitter); then resets it.
  void set_spawn_pose(int id, Vec2 xy, double yaw);

 private:
  struct Robot {
    Rng rng;
    std::array<double, kNumCommands> cmd{};
    bool held{false};
    int cell{0};
    int steps{0}, period_steps{0};
    std::array<double, kNumCommands> err_sum{};
    double speed_sum{0};  // commanded planar speed, summed over the episode's steps
    double travelled{0};  // m walked this episode, as terrain_progress counts it
    Vec2 last_xy{0, 0};
    int level{0}, column{0};
    Vec2 spawn{0, 0};
    std::optional<std::pair<Vec2, double>> fixed_spawn;  // set_spawn_pose's (x, y) and yaw
    JointVec a1{}, a2{}, qd_prev{};
    std::array<double, kNumFeet> air_time{};  // s since each foot last touched the ground
    std::array<uint8_t, kNumFeet> last_contact{};
  };
  void new_command(int id);
  void age_randomly();  // random_initial_age: the episodes in flight at random ages
  void close_period(int id, bool failed);
  void end_episode(int id, bool fell);
  void write_obs(int id, float* out) const;
  /// Robot i's reward inputs after the physics step, from the offsets it was given (12).
  LocoStep step_state(int id, const float* offsets);
  /// Episode ends and command periods, in robot order (the curricula's updates are deterministic).
  void end_of_step(StepResult& out);
  /// The logged means of the step.
  void log_step(StepResult& out, double penalty);

  LocomotionConfig config_;
  Terrain terrain_;
  std::unique_ptr<SimModel> model_;
  std::unique_ptr<SimBatch> sim_;
  WorldMaps maps_;
  LocalMapsConfig scan_;
  ObsLayout layout_, student_layout_;
  CommandCurriculum curriculum_;
  std::vector<Robot> robots_;
  LowLevelController controller_;  // the action map, the gait's phase and the student's o_p history
  // per-step scratch, allocated once
  std::vector<float> offsets_;                           // (num_envs x 12)
  std::vector<float> frame_;                             // (num_envs x 57) o_p after the step
  std::vector<std::array<double, kNumLocoTerms>> terms_;  // (num_envs)
  std::vector<uint8_t> collided_, restarted_;            // (num_envs)
  std::vector<FallCause> fall_causes_;                   // (num_envs) the last step's falls (kNone: none)
  std::vector<std::string> term_keys_;                    // "reward/<term>"
  std::vector<int> scored_cells_;
  std::vector<std::array<double, kNumCommands>> scored_errors_;
  double pass_rate_{-1};  // moving share of scored periods that passed (< 0: none scored yet)
  int episode_steps_{1000}, resample_steps_{500}, min_period_steps_{100};
  int64_t episodes_{0}, falls_{0};
  int64_t step_count_{0};  // policy steps since the start of training (the penalty curriculum's clock)
};

std::unique_ptr<VecEnv> make_locomotion(const ConfigReader& env, int num_envs, uint64_t seed);

}  // namespace hipan
