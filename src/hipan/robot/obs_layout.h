// every observation block's shape and named slices, defined once (SPEC §4).
// environments fill them, policies read them, exports carry them.
#pragma once

#include <string>
#include <vector>

namespace hipan {

struct ObsSlice {
  std::string name;
  int offset{0};
  int size{0};
};

struct ObsLayout {
  std::string name;
  std::vector<ObsSlice> slices;

  int size() const { return slices.empty() ? 0 : slices.back().offset + slices.back().size; }
  /// The slice called `name`; throws Error if there is none.
  const ObsSlice& at(const std::string& name) const;
  /// A layout from (name, size) pairs laid end to end.
  static ObsLayout sequential(std::string name, const std::vector<std::pair<std::string, int>>& parts);

  /// o_p (57): q, qdot, feet in the body frame, contacts, roll and pitch, body angular velocity,
  /// previous action.
  static const ObsLayout& proprioception();
  /// x_m (5): body linear velocity (body frame), body height above the ground, world roll.
  static const ObsLayout& motion_state();
  /// The randomised parameters in x_d (18): payload, com offset, friction, restitution, torque scale.
  static const ObsLayout& domain_parameters();
};

}  // namespace hipan
