// the navigator interface: the evaluation harness hands every navigator the
// same observation and asks for a command; it never knows which one it runs.
// HiPAN's students, its ablations and the classical baselines all sit behind it.
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hipan/body/body_model.h"
#include "hipan/deploy/high_level_obs.h"
#include "hipan/core/math.h"
#include "hipan/sense/camera.h"

namespace hipan {

class Planner;

/// What a navigator needs rendered or handed to it each step (the harness skips the rest).
struct NavNeeds {
  bool depth{false};       // the depth image
  bool local_maps{false};  // the privileged M_3D and M_2.5D (teachers)
  bool privileged{false};  // the planner and the true pose (the oracle)
  // the depth camera a learned navigator was trained on (its policy's metadata): its image size,
  // field of view and clip; 0: the harness's camera (fitted_camera)
  int camera_width{0}, camera_height{0};
  double hfov_deg{0}, vfov_deg{0}, clip{0};
};

/// `base` (the harness's camera: its mount and optics) with what `needs` asks for over it.
CameraConfig fitted_camera(CameraConfig base, const NavNeeds& needs);

/// NavObservation::proprioception's slots: the tier's vx, vy, wz, h, roll, pitch, then the last
/// command (5).
enum NavProprioception : int { kPropVx, kPropVy, kPropWz, kPropHeight, kPropRoll, kPropPitch, kPropLastCommand };

struct NavObservation {
  double time{0};  // s since the episode's start
  // the depth image (H x W, row-major, metres, clipped at camera->clip); null when not needed
  const float* depth{nullptr};
  const CameraConfig* camera{nullptr};
  // proprioception of the tier, by NavProprioception: [vx, vy, wz, h, roll, pitch, last command (5)]
  // (both tiers)
  std::vector<float> proprioception;
  // the imu's body angular velocity (wx, wy, wz) and the low level's motion estimate x_m_hat (vx,
  // vy, vz, h, roll; NavTier::motion_estimate): the student's o_p^H and x_m_hat (both tiers)
  std::array<float, 3> angular_velocity{};
  std::array<float, 5> motion_estimate{};
  Vec3 goal_body{Vec3::Zero()};  // the goal relative to the base, in the body frame
  // odometry: the pose in the episode's start frame (dead reckoning; exact in the body tier)
  double odom_x{0}, odom_y{0}, odom_yaw{0};
  // privileged, for teachers and the oracle only
  const float* map3d{nullptr};
  const float* map25d{nullptr};
  const TierState* true_state{nullptr};  // the tier's state: pose, velocities, posture
};

struct EpisodeStart {
  Vec3 start{Vec3::Zero()};  // x, y, yaw in the world
  Vec2 goal{0, 0};
  uint64_t seed{0};          // the episode's own stream (navigators with noise draw from it)
  Vec2 world_size{0, 0};     // m, the world's extent from (0, 0) (a teacher's visit counts); 0: not given
};

class Navigator {
 public:
  virtual ~Navigator() = default;
  virtual std::string name() const = 0;
  virtual NavNeeds needs() const = 0;
  virtual void reset(const EpisodeStart& start) = 0;
  virtual Command act(const NavObservation& obs) = 0;
};

/// Everything a navigator factory may use: the world's planner (privileged navigators only).
class PolicyFile;

struct NavContext {
  const Planner* planner{nullptr};
  std::shared_ptr<const PolicyFile> policy;  // a learned navigator's weights, shared read-only
  Posture nominal{0.30, 0.0};
  CameraConfig camera;
  // the low level's measured posture table (falls per second by commanded posture), for navigators
  // that choose postures (the oracle); null or empty: not known
  const PostureTable* posture_table{nullptr};
  std::filesystem::path navigators_file;  // the methods' parameters; empty: configs/nav/navigators.yaml
};

/// The action mapping a learned high-level policy trained with (its "navigation" metadata's action
/// centre and half width; SPEC §3's when the file has none); a malformed one is an Error naming it.
CommandMap policy_command_map(const PolicyFile& policy);

/// The registered methods: "oracle", "bug", "wall-following", "goal-wall-following", "hipan-teacher",
/// "hipan" (the student). A new method registers in navigator.cc's table; the harness and the cli
/// take it by name.
std::vector<std::string> navigator_names();
/// Refuses an unknown method with the known ones.
void check_navigator_name(const std::string& name);
/// A learned method's weights, loaded and checked once: `given`, or its shipped file when empty;
/// `loaded` (optional) names the file read. nullptr for a method that takes none (then a given
/// file is a UsageError).
std::shared_ptr<const PolicyFile> load_navigator_policy(const std::string& name, const std::string& given,
                                                        std::filesystem::path* loaded = nullptr);
/// Makes a fresh navigator; an unknown name is a UsageError listing the known ones. A learned
/// method without context.policy loads its default file.
std::unique_ptr<Navigator> make_navigator(const std::string& name, const NavContext& context);

}  // namespace hipan
