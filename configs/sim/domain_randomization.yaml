# domain-randomisation presets (SPEC §6, the paper's Table of randomised parameters).
# each parameter is drawn per episode ~ U(lo, hi); the torque scale per motor.
# restitution is mapped to the contact damping ratio zeta = -ln(e) / sqrt(pi^2 + ln(e)^2)
# (mujoco has no restitution coefficient); pushes are planar velocity kicks of the trunk.
none:
  payload: [0.0, 0.0]
  com_offset: [0.0, 0.0]
  friction: [0.8, 0.8]
  restitution: [0.0, 0.0]
  torque_scale: [1.0, 1.0]
  push_interval: 0        # no pushes
train:
  payload: [0.0, 3.0]         # kg, SPEC §6 train
  com_offset: [-0.1, 0.1]     # m, each axis
  friction: [0.7, 1.2]
  restitution: [0.0, 0.1]
  torque_scale: [0.9, 1.1]
  push_interval: 10.0         # s, paper §IV-D: random body-force impulses every 10 s
  push_velocity: 0.5          # m/s per planar axis (our choice; the paper gives no magnitude)
test:
  payload: [0.0, 5.0]         # kg, SPEC §6 test
  com_offset: [-0.15, 0.15]
  friction: [0.4, 1.5]
  restitution: [0.0, 0.3]
  torque_scale: [0.8, 1.3]
  push_interval: 10.0
  push_velocity: 0.5
train-contact:                # issue #45 (the low level v8l): train's, with the shoves a wall gives
  payload: [0.0, 3.0]
  com_offset: [-0.1, 0.1]
  friction: [0.7, 1.2]
  restitution: [0.0, 0.1]
  torque_scale: [0.9, 1.1]
  push_interval: 10.0
  push_velocity: 0.5
  shove_interval: 5.0         # s (ours)
  shove_velocity: 0.6         # m/s sideways, U(0.3, 0.6) either side: the hard collisions' shoves. a collision's
                              # largest 0.1 s shove on the physics tier (v7, HiPAN's student and Bug) is 0.23
                              # median, 0.31-0.40 at p75, 0.48-0.76 at p90 (docs/history/training-log.md, "v8l")
  shove_yaw_rate: 0.5         # rad/s, U(-0.5, 0.5): a shoulder's brush also turns the body
