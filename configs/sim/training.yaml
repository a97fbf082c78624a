# the low level's training physics (issue #18): sim.yaml's settings but for the legs against the
# heightfield, which meet its surface in closed form (docs/simulation.md, "The legs against the
# heightfield in closed form"). configs/train/locomotion-*.yaml train under it (env.sim_config).
# when a low level trained under it ships, sim.yaml (the physics tier) takes `analytic` too.
base: sim.yaml
solver:
  hfield_collider: analytic  # against the surface in closed form: 1.43x the roll-out (sim.yaml: mujoco's MPR)
falls:
  trunk_obstacle_contact: false  # issue #45: the trunk brushing or bumping a box (the terrain's obstacle column)
                                 # walks on, so the walker learns to survive it; on the ground it is a fall
