// the fast body tier (SPEC Departures 2): a planar body that tracks the high
// level's commands through the low level's measured response (delay, lag,
// gain, acceleration limit, noise), follows the ground, and carries the
// posture-dependent body volume of RobotShape. motion into an obstacle is
// blocked (the body slides along it where it can) and raises the collision
// flag. one step is one high-level step (10 hz), in low-level sub-steps.
#pragma once

#include <array>
#include <deque>

#include "hipan/body/response.h"
#include "hipan/core/config.h"
#include "hipan/core/rng.h"
#include "hipan/robot/robot_shape.h"
#include "hipan/world/maps.h"

namespace hipan {


struct BodyConfig {
  double dt{0.1};      // s, one high-level step (SPEC §5: 10 hz)
  int substeps{2};     // 0.05 s each: fine enough for 0.1 m cells at 1.5 m/s
  bool noise{true};    // tracking noise from the response model
  double margin{0.0};  // m added around the body volume in the collision check
  bool falls{true};    // the fall hazard, where the response model has a posture table
  double pitch_base{0.376};  // m between the front and rear hips (reference/unitree-go1.md): the
                             // body's pitch follows the ground's slope over this base
  static BodyConfig from_config(const ConfigReader& c);
};

struct BodyState {
  double x{0}, y{0}, yaw{0};
  double vx{0}, vy{0}, wz{0};  // achieved, body frame (what actually moved the body)
  double height{0.30}, roll{0};  // achieved posture
  double pitch{0};               // the ground's slope under the body along its heading (nose up < 0)
  double z{0.30};                // base height in the world: ground + height
};

/// What every body in one world shares, built once: the maps, the shape, and how far each cell is
/// from anything that could touch the body (so checks in open space cost one lookup).
struct BodyWorld {
  BodyWorld(const WorldMaps& maps, const RobotShape& shape);
  const WorldMaps& maps;
  const RobotShape& shape;
  std::vector<float> hazard_distance;  // (ny x nx) m to the nearest cell that could meet any posture
  double circumradius{0};              // m, of the body footprint at any roll
};

class BodyModel {
 public:
  BodyModel(const BodyWorld& world, const ResponseModel& response, const BodyConfig& config = {});

  /// Starts at rest in a posture; the response's memory (delays, lags, noise) is cleared.
  void reset(double x, double y, double yaw, const Posture& posture);
  /// One high-level step under command c; true if the body met an obstacle during it.
  bool step(const Command& command, Rng& rng);
  const BodyState& state() const { return state_; }
  /// True once the fall hazard struck this episode (config.falls and a measured posture table:
  /// per step, probability 1 - exp(-rate dt), rate the posture table's at the commanded posture
  /// plus, where measured, the roll-rate table's excess at the roll command's change over the step).
  bool fell() const { return fell_; }
  /// The fall was a knock's (the response's knock hazard at a collision's onset), not the posture's.
  bool knocked() const { return knocked_; }
  /// True if the body volume at this pose and posture meets the world (or leaves the map).
  bool collides(double x, double y, double yaw, double height, double roll) const;
  const BodyConfig& config() const { return config_; }
  const WorldMaps& maps() const { return maps_; }
  double ground_at(double x, double y) const;

 private:
  const BodyWorld& world_;
  const WorldMaps& maps_;
  const RobotShape& shape_;
  ResponseModel response_;
  BodyConfig config_;
  BodyState state_;
  std::array<double, kNumCommands> mean_{};   // the lagged, noise-free response
  std::array<double, kNumCommands> noise_{};  // ar(1) tracking noise per channel
  std::deque<Command> history_;               // commands per sub-step, newest last (the delays)
  int max_delay_steps_{0};
  bool fell_{false}, knocked_{false};
  bool last_hit_{false};  // the last step collided (a collision's onset is a hit after none)
  double last_roll_command_{0};  // the previous step's (clipped) roll command: the roll-rate hazard
  /// The ground's slope along the heading, as a pitch.
  double pitch_at(double x, double y, double yaw) const;
};

}  // namespace hipan
