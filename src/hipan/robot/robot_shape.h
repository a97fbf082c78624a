// the go1's body volume as a function of posture: body height h above the
// ground and roll θx. one model for the planner, the body model and the
// collision checks. the body is a trunk section (width over the hips, trunk
// thickness) rolled about the forward axis, over a footprint of the body's
// length; the legs fill the space from the ground up to the trunk.
#pragma once

#include <array>

#include "hipan/core/config.h"

namespace hipan {

/// A posture: body height above the ground (m) and world-frame roll (rad).
/// positive roll raises the left side.
struct Posture {
  double height{0.30};
  double roll{0.0};
};

struct RobotShapeConfig {
  double half_length{0.30};     // m; the go1 is ~0.60 m long with the head (reference/unitree-go1.md)
  double half_width{0.15};      // m; ~0.30 m wide over the hips
  double half_thickness{0.06};  // m; trunk box half height 0.057
  double nominal_height{0.30};  // m; trunk height at q0 (reference/unitree-go1.md)
  std::array<double, 2> height_limits{0.10, 0.40};  // m; SPEC §3, command h
  double max_roll{1.0};         // rad; SPEC §3, command θx
  double min_belly{0.03};       // m; the lowest trunk point stays this high
  double margin{0.02};          // m; gap kept to obstacles
  double max_step{0.10};        // m; the highest ground step walked over

  static RobotShapeConfig from_config(const ConfigReader& c);
};

class RobotShape {
 public:
  explicit RobotShape(const RobotShapeConfig& config = {});

  const RobotShapeConfig& config() const { return config_; }
  Posture nominal() const { return {config_.nominal_height, 0.0}; }

  /// Reachable heights at this roll: [lo, hi]; lo > hi means none.
  std::array<double, 2> height_range(double roll) const;
  bool reachable(const Posture& p) const;
  /// Lateral extent [v_min, v_max] of the rolled trunk section (body y, left +).
  std::array<double, 2> lateral_extent(double roll) const;
  /// Height of the body's top above the ground at lateral offset v, minus the
  /// body height: the section's upper envelope. -inf outside the extent.
  double top_offset(double v, double roll) const;
  /// The highest top offset over lateral offsets [v0, v1]; -inf if the
  /// interval misses the body.
  double max_top_offset(double v0, double v1, double roll) const;
  /// Height of the body's highest point above the ground.
  double top_height(const Posture& p) const;
  /// The lowest top height of any reachable posture (the deepest crouch).
  double lowest_top() const;

  /// The rolled trunk section's corners (lateral, vertical offset from the body centre).
  using Section = std::array<std::array<double, 2>, 4>;
  Section section(double roll) const;
  /// top_offset on a section computed once (the hot path of collision checks).
  static double top_offset(double v, const Section& section);

 private:
  RobotShapeConfig config_;
};

}  // namespace hipan
