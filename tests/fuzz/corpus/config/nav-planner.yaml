# the privileged planner (src/hipan/plan/planner.h; docs/planning.md): maps, the robot's body for
# collision checks, traversability, the gvd. read by every benchmark command through
# reach_planner_config, which then narrows the shape's height and roll to the low level's measured
# reach (models/lowlevel/response.yaml). the numbers equal the code's defaults (a test holds it).
maps:
  resolution: 0.1        # m (paper §IV-B: the local maps are at 0.1 m)
  z_top: 2.0             # m, the voxels' top
shape:                   # the body as a box section (../shared/reference/unitree-go1.md)
  half_length: 0.30      # m: ~0.60 m long with the head
  half_width: 0.15       # m: ~0.30 m wide over the hips
  half_thickness: 0.06   # m: the trunk box's half height, 0.057
  nominal_height: 0.30   # m: the trunk at q0
  height_limits: [0.10, 0.40]  # m (SPEC §3, the command h), narrowed to the measured reach
  max_roll: 1.0          # rad (SPEC §3, the command roll), narrowed to the measured reach
  min_belly: 0.03        # m: the lowest trunk point stays this high
  margin: 0.02           # m kept to obstacles
  max_step: 0.10         # m: the highest ground step walked over
traversability:
  headings: 16           # heading classes over 180 degrees
  rolls: [0.0, 0.25, -0.25, 0.5, -0.5, 0.75, -0.75, 1.0, -1.0]  # rad, tried in this order
gvd:
  min_clearance: 0.0     # m: voronoi cells closer than this to an obstacle are dropped
  off_gvd_weight: 4.0    # the cost factor off the diagram in the gvd search (the curriculum's paths)
