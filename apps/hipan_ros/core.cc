#include "core.h"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "hipan/core/error.h"
#include "hipan/core/files.h"
#include "hipan/deploy/input_checks.h"
#include "hipan/deploy/runtime.h"
#include "hipan/eval/evaluation.h"
#include "hipan/nav/hipan_student.h"
#include "hipan/nav/runtime_navigator.h"
#include "hipan/robot/kinematics.h"
#include "hipan/sense/sense_config.h"
#include "hipan/tier/simulated_robot.h"
#include "hipan/world/family.h"

namespace hipan::ros_core {

namespace {

// hipan's errors into the wall's: usage errors as invalid_argument
template <class F>
auto guarded(F&& f) {
  try {
    return f();
  } catch (const UsageError& e) {
    throw std::invalid_argument(e.what());
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::exception& e) {
    throw std::runtime_error(e.what());
  }
}

// roll, pitch, yaw of a quaternion (w, x, y, z), refused unless it is unit
Refusal euler_of(const std::array<double, 4>& q, Vec3& rpy) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!std::isfinite(n) || std::abs(n - 1) > 1e-3) return fmt::format("orientation not a unit quaternion (norm {})", n);
  rpy = euler_xyz_of_quaternion(q[0] / n, q[1] / n, q[2] / n, q[3] / n);
  return {};
}

class Node : public NodeCore {
 public:
  explicit Node(NodeFiles f) : depth_unit_(f.depth_unit) {
    const std::filesystem::path models = repository_dir() / "models";
    auto or_shipped = [](std::string& file, const std::filesystem::path& shipped) {
      if (file.empty()) file = shipped.string();
    };
    or_shipped(f.runtime_config, config_dir() / "deploy" / "runtime.yaml");
    or_shipped(f.low_level_policy, models / "lowlevel" / "student.safetensors");
    or_shipped(f.motion_estimator, models / "lowlevel" / "motion_estimator.safetensors");
    or_shipped(f.high_level_policy, default_student_policy());
    or_shipped(f.sense_config, config_dir() / "sense.yaml");
    RuntimeConfig config = RuntimeConfig::from_config(ConfigReader::load(f.runtime_config));
    if (f.dry_run >= 0) config.safety.dry_run = f.dry_run == 1;
    NavContext context;
    context.policy = load_student_policy(f.high_level_policy);
    context.camera = SenseConfig::load(f.sense_config).camera;
    auto navigator = std::make_unique<RuntimeNavigator>(make_navigator("hipan", context), context.camera);
    camera_ = fitted_camera(context.camera, navigator->navigator().needs());
    runtime_ = std::make_unique<OnboardRuntime>(
        config, LowLevelController::load(1, f.low_level_policy, f.motion_estimator), std::move(navigator));
    config_ = config;
    describe_ = fmt::format("high level {}; its camera {} x {}, hfov {:.0f} deg; dry run {}", f.high_level_policy,
                            camera_.width, camera_.height, camera_.hfov_deg, config.safety.dry_run ? "on" : "off");
  }
  Refusal on_depth(const ImageData& image, double stamp, double at) override {
    DepthImage d;
    d.encoding = image.encoding, d.width = image.width, d.height = image.height, d.step = image.step;
    d.big_endian = image.big_endian;
    d.data.assign(reinterpret_cast<const char*>(image.data), image.size);
    const InputCheck c = depth_to_metres(d, depth_unit_, metres_);
    if (!c.ok) return own("depth: " + c.reason);
    runtime_->on_depth(metres_, static_cast<int>(image.width), static_cast<int>(image.height), stamp, at);
    return refused_since();
  }
  Refusal on_imu(const std::array<double, 4>& q, const std::array<double, 3>& rates, double stamp, double at) override {
    Vec3 rpy;
    if (Refusal r = euler_of(q, rpy); !r.empty()) return own("imu: " + r);
    runtime_->on_imu(rpy.x(), rpy.y(), rates, stamp, at);
    return refused_since();
  }
  Refusal on_odometry(double x, double y, const std::array<double, 4>& q, const std::array<double, 3>& v, double stamp,
                      double at) override {
    Vec3 rpy;
    if (Refusal r = euler_of(q, rpy); !r.empty()) return own("odometry: " + r);
    runtime_->on_odometry(x, y, rpy.z(), v, stamp, at);
    return refused_since();
  }
  Refusal on_joints(const std::vector<std::string>& names, const std::vector<double>& position,
                    const std::vector<double>& velocity, double stamp, double at) override {
    std::array<double, kNumJoints> q{}, qd{};
    const InputCheck c = joints_from_state(names, position, velocity, RobotSpec::go1(), q, qd);
    if (!c.ok) return own("joint state: " + c.reason);
    runtime_->on_joints(q, qd, foot_forces_, stamp, at);
    return refused_since();
  }
  Refusal on_foot_forces(const std::vector<double>& forces) override {
    if (forces.size() != kNumFeet) return own(fmt::format("foot forces: {} values, expected 4 (FL, FR, RL, RR)", forces.size()));
    for (int k = 0; k < kNumFeet; ++k) {
      if (!std::isfinite(forces[k])) return own("foot forces: not finite");
      foot_forces_[k] = forces[k];
    }
    return {};
  }
  Refusal set_goal(double x, double y, double at) override {
    const InputCheck c = runtime_->set_goal({x, y}, at);
    return c.ok ? Refusal{} : refused_since();  // the runtime counts it
  }
  MotorCommand tick(double now) override {
    const JointCommand& c = runtime_->tick(now);
    MotorCommand m;
    m.q = c.q, m.kp = c.kp, m.kd = c.kd, m.send = c.send;
    return m;
  }
  std::array<double, 5> command() const override { return runtime_->status().command; }
  std::string goal_status() const override { return goal_status_name(runtime_->status().goal); }
  std::string status_json() const override {
    const RuntimeStatus& s = runtime_->status();
    return nlohmann::json({{"goal", goal_status_name(s.goal)},
                           {"reason", s.reason},
                           {"safety", safety_mode_name(s.safety)},
                           {"safety_reason", s.safety_reason},
                           {"command", s.command},
                           {"ticks", s.ticks},
                           {"high_level_steps", s.high_level_steps},
                           {"refused_inputs", s.refused_inputs + own_refused_},
                           {"last_refusal", last_refusal_},
                           {"latency_ms", latency_json()}})
        .dump();
  }
  nlohmann::json latency_json() const {
    const LatencySummary l = runtime_->latency();
    return {{"steps", l.steps}, {"median", l.median_ms}, {"p99", l.p99_ms}, {"compute_median", l.compute_median_ms},
            {"compute_p99", l.compute_p99_ms}};
  }
  double tick_hz() const override { return config_.tick_hz; }
  int high_level_every() const override { return config_.high_level_every; }
  std::string describe() const override { return describe_; }

 private:
  // a refusal inside the runtime (out of order, a changed size, not finite) since the last call
  Refusal refused_since() {
    const RuntimeStatus& s = runtime_->status();
    if (s.refused_inputs == refused_) return {};
    refused_ = s.refused_inputs;
    return last_refusal_ = s.last_refusal;
  }
  // a refusal before the runtime (a message it cannot read), counted beside the runtime's
  Refusal own(const std::string& why) {
    ++own_refused_;
    return last_refusal_ = why;
  }

  double depth_unit_{0.001};
  RuntimeConfig config_;
  CameraConfig camera_;
  std::unique_ptr<OnboardRuntime> runtime_;
  std::vector<float> metres_;
  std::array<double, kNumFeet> foot_forces_{};
  int64_t refused_{0}, own_refused_{0};
  std::string last_refusal_, describe_;
};

class Sim : public SimCore {
 public:
  explicit Sim(const SimOptions& o) {
    eval_ = EvalConfig::load_default();
    check_dr_preset(o.dr);
    eval_.physics.dr = o.dr;
    const FamilyConfig family = load_family(o.family);
    const uint64_t seed = o.world_seed < 0 ? family.benchmark_seed : static_cast<uint64_t>(o.world_seed);
    world_ = NavWorld::build(o.family, seed, o.per_band, eval_.planner());
    if (o.task < 0 || o.task >= static_cast<int>(world_->tasks.tasks.size())) {
      throw UsageError(fmt::format("--task: {} is not one of the {} tasks of {} world {}", o.task,
                                   world_->tasks.tasks.size(), o.family, seed));
    }
    task_ = world_->tasks.tasks[o.task];
    world_->ensure_physics(eval_.physics);
    dt_ = world_->physics->sim().solver.timestep;
    // the camera the node's student trained with (its metadata), as the evaluation renders it
    const HipanStudentNavigator student(load_student_policy(o.policy.empty() ? default_student_policy() : std::filesystem::path(o.policy)));
    const CameraConfig camera = fitted_camera(eval_.camera, student.needs());
    const int every = std::max(1, static_cast<int>(std::lround(1.0 / (dt_ * o.depth_hz))));
    robot_ = std::make_unique<SimulatedRobot>(*world_->physics, camera, every, o.seed);
    robot_->reset(task_.start.x(), task_.start.y(), task_.start.z());
    describe_ = fmt::format("{} world {}, task {}: start ({:.2f}, {:.2f}), goal ({:.2f}, {:.2f}), l {:.1f} m; camera {} x {}",
                            o.family, seed, task_.id, task_.start.x(), task_.start.y(), task_.goal.x(), task_.goal.y(),
                            task_.shortest_path_m, camera.width, camera.height);
  }
  bool step(const MotorCommand& c) override {
    JointCommand j;
    j.q = c.q, j.kp = c.kp, j.kd = c.kd, j.send = c.send;
    return robot_->step(j);
  }
  SimSensors sense() override {
    SimSensors s;
    const RobotMeasurement m = robot_->measure();
    s.q = m.q, s.qd = m.qd, s.foot_force = m.foot_force, s.rates = m.angular_velocity;
    const SimulatedRobot::Odometry o = robot_->odometry();
    s.x = o.x, s.y = o.y, s.z = o.z, s.yaw = o.yaw, s.velocity_body = o.velocity_body;
    const Eigen::Quaterniond q(rotation_xyz(m.roll, m.pitch, o.yaw));
    s.orientation = {q.w(), q.x(), q.y(), q.z()};
    s.depth_due = robot_->depth_due();
    if (s.depth_due) s.depth = &robot_->render_depth(), s.width = robot_->camera().width, s.height = robot_->camera().height;
    return s;
  }
  double dt() const override { return dt_; }
  double time() const override { return robot_->ticks() * dt_; }
  std::array<double, 2> goal() const override { return {task_.goal.x(), task_.goal.y()}; }
  double goal_radius() const override { return eval_.success_radius; }
  bool fell() const override { return robot_->fell(); }
  std::string describe() const override { return describe_; }

 private:
  EvalConfig eval_;
  std::unique_ptr<NavWorld> world_;
  NavTask task_;
  double dt_{0.005};
  std::unique_ptr<SimulatedRobot> robot_;
  std::string describe_;
};

}  // namespace

const std::vector<std::string>& joint_names() {
  static const std::vector<std::string> names(RobotSpec::go1().joint_names.begin(), RobotSpec::go1().joint_names.end());
  return names;
}

std::unique_ptr<NodeCore> NodeCore::create(const NodeFiles& files) {
  return guarded([&]() -> std::unique_ptr<NodeCore> { return std::make_unique<Node>(files); });
}

std::unique_ptr<SimCore> SimCore::create(const SimOptions& options) {
  return guarded([&]() -> std::unique_ptr<SimCore> { return std::make_unique<Sim>(options); });
}

}  // namespace hipan::ros_core
