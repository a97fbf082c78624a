# the physics tier (docs/simulation.md). solver settings were chosen by measuring
# stability and speed together (docs/simulation.md, "Solver settings").
solver:                # issue #18 (2026-12-17): pyramidal, 8 iterations and box bodies, from elliptic and
                       # 20 (configs/sim/reference.yaml); the measured table: docs/simulation.md
  timestep: 0.005      # s; legged_gym's dt (reference/unitree-go1.md)
  cone: pyramidal      # no cone hessian for newton to update: 1.7x the locomotion roll-out
  impratio: 100        # with it the pyramidal cone holds a stand as the elliptic did (creep < 1 cm)
  iterations: 8        # the open-loop trot keeps 90 % of its speed at 8 (3: 30 %)
  collisions: all      # classes: +24 % more, but the legs would pass through the terrain's stair risers
  box_bodies: true     # the world's boxes pruned by mujoco's broadphase (benchmark worlds)
  hfield_collider: mujoco  # the legs against the heightfield: libccd's MPR prism by prism, under which low-level
                           # v1-v8k trained. the closed form (analytic, 1.43x the roll-out) is the next low level's
                           # (configs/sim/training.yaml): v7 falls more under it on the physics tier (docs/simulation.md),
                           # so it waits for a low level trained under it, whose ship switches it on here too
decimation: 4          # 50 hz policy (SPEC §4)
max_joint_velocity: 100.0   # beyond this the state counts as unstable
falls:
  min_height: 0.05     # m, trunk above the ground
  roll_margin: 0.8     # rad beyond the band from upright (0) to the commanded roll
  max_pitch: 1.0       # rad
  trunk_contact: true
  trunk_obstacle_contact: false  # issue #46 (2026-12-25): the trunk against a box is a collision, counted, and the
                                 # episode goes on (the paper counts collisions per episode, Fig. 7); on the ground
                                 # it is a fall. before, the benchmark ended an episode on either (legged_gym's base
                                 # contact): Complex-2's HiPAN lost a third of its episodes to overhang touches
