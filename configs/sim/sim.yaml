# the physics tier (docs/simulation.md). solver settings were chosen by measuring
# stability and speed together (docs/simulation.md, "Solver settings").
solver:
  timestep: 0.005      # s; legged_gym's dt (reference/unitree-go1.md)
  cone: elliptic
  impratio: 100
  iterations: 20
decimation: 4          # 50 hz policy (SPEC §4)
max_joint_velocity: 100.0   # beyond this the state counts as unstable
falls:
  min_height: 0.05     # m, trunk above the ground
  roll_margin: 0.8     # rad beyond the band from upright (0) to the commanded roll
  max_pitch: 1.0       # rad
  trunk_contact: true
