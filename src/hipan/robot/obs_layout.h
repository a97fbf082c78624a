// the go1's observation blocks (SPEC §4), defined once. environments fill
// them, policies read them, exports carry them.
#pragma once

#include "hipan/core/obs_layout.h"

namespace hipan {

/// o_p (57): q, qdot, feet in the body frame, contacts, roll and pitch, body angular velocity,
/// previous action.
const ObsLayout& proprioception_layout();
/// x_m (5): body linear velocity (body frame), body height above the ground, world roll.
const ObsLayout& motion_state_layout();
/// The randomised parameters in x_d (18): payload, com offset, friction, restitution, torque scale.
const ObsLayout& domain_parameters_layout();

}  // namespace hipan
