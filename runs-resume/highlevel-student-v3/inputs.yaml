/work/main/configs/nav/planner.yaml: |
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

/work/main/configs/rewards/navigation.yaml: |
  # the high level's reward table (paper Sec. IV-B, its high-level reward table; SPEC §5): the one place
  # these weights are written. NavRewardConfig starts from this file; a run's `env.rewards` section
  # lists only what it changes (configs/train/navigation-*.yaml), and its config.yaml records them all.
  r1_goal_arrival: 5.0       # 1[||p_gs - p_B|| < 0.1 m]
  r2_state_count: 0.5        # 1 / sqrt(eta(p_B,xy))
  r3_desired_speed: 0.25     # exp(-|v_des - ||v_B,xy||| / 0.3)
  speed_sigma: 0.3           # r3's kernel, m/s
  r4_command_rate: -0.1      # ||c_t - c_{t-1}||^2
  r5_smooth_command: -0.1    # ||c_t - 2 c_{t-1} + c_{t-2}||^2
  r6_tracking_error: -0.2    # ||c - [v_x, v_y, w_z, h_B, roll_B]||
  r7_body_velocity: -0.1     # |v_z|^2 + ||w_xy||^2
  r8_nominal_posture: -0.04  # ||q - q0||^2
  r9_command_limit: -2.5     # 1[any command beyond its limit]
  r10_collision: -2.5        # 1[collision]
  # ours, not in the table: off unless a run turns them on (docs/navigation-teacher.md)
  r11_progress: 0.0          # potential-based progress towards the observed sub-goal, per metre
  r12_backward: 0.0          # the backward speed, per m/s
  r13_fall: 0.0              # a fall, on the step that ends the episode in one

/work/main/configs/sense.yaml: |
  # what the robot senses. numbers from the paper name their place; the rest are
  # our choices (docs/observations.md).
  camera:
    width: 320            # px, SPEC §5: the depth image is 180 x 320
    height: 180
    hfov_deg: 87.0        # d435i depth field of view
    vfov_deg: 58.0
    position: [0.25, 0.0, 0.12]   # m in the body frame, paper §IV-D (zero tilt)
    pitch: 0.0
    clip: 4.0             # m, paper §IV-D: clip at 4 m, then normalise to [0, 1]
    near: 0.01
  augment:                # training only, paper §IV-D: random erasing, gaussian blur, additive noise
    erase_prob: 0.5
    erase_max_count: 3
    erase_area: [0.01, 0.06]
    erase_aspect: [0.3, 3.3]
    erase_value: 0.0
    blur_prob: 0.3
    blur_sigma: [0.5, 1.5]
    noise_std: 0.01
    mount_offset: 0.05      # m, paper §IV-D: Δp ~ U(-0.05, 0.05)^3, per episode
    pitch_offset_deg: 2.5   # deg, paper §IV-D: Δθy ~ U(-2.5°, 2.5°), per episode
  preprocess:             # the robot's realsense, paper §V-D: clipped, normalised and hole-filled
    depth_unit: 0.001     # m per 16-bit unit (mm)
    fill: nearest         # nearest | farthest | none
    max_fill_passes: 64
  local_maps:             # paper §IV-B: M_3D 14x11x11 and M_2.5D 31x21 at 0.1 m; extents are ours
    map3d_x: {n: 14, start: -0.4, step: 0.1}
    map3d_y: {n: 11, start: -0.5, step: 0.1}
    map3d_z: {n: 11, start: 0.1, step: 0.1}   # above the ground: bumps below 0.1 m do not show
    map25d_x: {n: 31, start: -1.0, step: 0.1}
    map25d_y: {n: 21, start: -1.0, step: 0.1}
    elevation_clip: 1.0
    scan_x: {n: 17, start: -0.8, step: 0.1}   # legged_gym's measured_points_x
    scan_y: {n: 11, start: -0.5, step: 0.1}

/work/main/configs/worlds/tiles.yaml: |
  # wave function collapse tile rules (simple tiled model). SPEC §2: the tiles
  # are flat, rough and obstructed surfaces.
  #
  # sockets: one string per edge, [north, east, south, west], each read
  # clockwise around the tile (north edge west->east, east edge north->south,
  # south edge east->west, west edge south->north). one letter per half edge:
  # f = free, b = blocked. two tiles may touch when the socket of one equals the
  # reversed socket of the other, so blocked halves always continue into the
  # neighbour and obstructions join into longer shapes.
  # rotations: quarter turns clockwise (degrees) that also exist as variants.
  # geometry.blocks: [x0, y0, x1, y1] in tile units, (0, 0) = south-west corner.
  tile_size: 2.0  # m; 10 x 10 tiles in a 20 x 20 m world
  tiles:
    - name: flat
      weight: 4.0
      sockets: [ff, ff, ff, ff]
      geometry: {type: flat}
    - name: rough
      weight: 3.0
      sockets: [ff, ff, ff, ff]
      # bumps of a few centimetres, that a go1 walks over; they fade to zero on
      # the tile border so rough and flat tiles join without a step
      geometry: {type: rough, amplitude: 0.04, wavelength: 0.6}
    - name: half
      weight: 1.0
      rotations: [0, 90, 180, 270]
      sockets: [bb, bf, ff, fb]
      geometry: {type: obstructed, height: 0.6, blocks: [[0.0, 0.5, 1.0, 1.0]]}
    - name: corner
      weight: 1.0
      rotations: [0, 90, 180, 270]
      sockets: [fb, bf, ff, ff]
      geometry: {type: obstructed, height: 0.6, blocks: [[0.5, 0.5, 1.0, 1.0]]}
    - name: inner-corner
      weight: 0.5
      rotations: [0, 90, 180, 270]
      sockets: [bb, bb, bf, fb]
      geometry: {type: obstructed, height: 0.6, blocks: [[0.0, 0.5, 1.0, 1.0], [0.5, 0.0, 1.0, 0.5]]}
    - name: pillar
      weight: 0.5
      sockets: [ff, ff, ff, ff]
      geometry: {type: obstructed, height: 0.8, blocks: [[0.35, 0.35, 0.65, 0.65]]}

/work/main/configs/worlds/train.yaml: |
  # the training worlds (SPEC §2: six 20 x 20 m worlds; paper §IV-D): a mix of
  # every feature the benchmarks test.
  family: train
  description: training worlds, a mix of rough ground, obstructed tiles, dead ends, rooms and overhangs
  benchmark_seed: 11
  training_seeds: [11, 12, 13, 14, 15, 16]
  # held-out validation worlds (issue #44): recipes are chosen and training is watched on these, never
  # trained on (scripts/eval-heldout); 101-102 took the v2f diagnostics. tests/world/family_test.cc
  # holds them apart from the training seeds and every benchmark family's evaluated seeds
  heldout_seeds: [201, 202, 203, 204, 205, 206]
  size: [20, 20]  # m, SPEC §2
  ground: {resolution: 0.1}
  wfc:
    tiles: tiles.yaml
    weights: {flat: 4, rough: 3, half: 0.8, corner: 0.8, inner-corner: 0.3, pillar: 0.4}
  placement:
    segments: {count: 5, length: [2.0, 5.0]}
    dead_ends: {count: 2, width: [1.0, 1.6], depth: [2.5, 5.0]}
    rooms: {count: 1, size: [4.0, 6.0], doors_min: 1, doors_max: 2}
    tables: {count: 4}
    floating: {count: 4}

/work/main/models/lowlevel/response.yaml: |
  format: hipan-response/1
  source: "measured: locomotion (test preset, flat ground)"
  channels:
    vx:
      range: [-1.5, 1.4999999999999998]
      accel: 6.2421049224212766
      points:
        - {command: 0.5, delay: 0.021149116923764814, tau: 0.31298904538341155, gain: 0.82712968201114556, noise: 0.13010359751852441}
        - {command: 1, delay: 0.064683657500558919, tau: 0.14531634249944106, gain: 0.56873068289512541, noise: 0.21222225861499269}
        - {command: 1.5, delay: 0.0064654594232059024, tau: 2.0335345405767939, gain: 0.2585375824863958, noise: 0.28270084857649602}
    vy:
      range: [-1, 1]
      accel: 5.3089032880961895
      points:
        - {command: 0.33300000000000002, delay: 0.020574558461882407, tau: 0.0894254415381176, gain: 0.74164386218429312, noise: 0.11012924909395905}
        - {command: 0.66700000000000004, delay: 0.00057455846188240664, tau: 0.24591996422982337, gain: 0.63347514136461547, noise: 0.12267317649482933}
        - {command: 1, delay: 0.012327297116029513, tau: 0.16767270288397046, gain: 0.56904493392910815, noise: 0.17362835545739233}
    wz:
      range: [-1.5, 1.4999999999999998]
      accel: 36.396666458740704
      points:
        - {command: 0.5, delay: 0.017767819807735299, tau: 0.021178180192264699, gain: 0.69820077590869378, noise: 0.22801113917184032}
        - {command: 1, delay: 0.016589639615470601, tau: 0.032356360384529395, gain: 0.75424771285870285, noise: 0.28030452686043328}
        - {command: 1.5, delay: 0.017643639615470601, tau: 0.022356360384529397, gain: 0.76537275044953346, noise: 0.31511489444610019}
    h:
      range: [0.10000000000000001, 0.40000000000000008]
      accel: 1.4335824442761276
      points:
        - {command: 0.10000000000000001, delay: 0.050574558461882399, tau: 0.0894254415381176, gain: 1.5378541937896186, noise: 0.00321136935952669}
        - {command: 0.16, delay: 0.028218198077353009, tau: 0.11178180192264699, gain: 1.1949084331281481, noise: 0.012143247063494303}
        - {command: 0.22, delay: 0.028218198077353009, tau: 0.11178180192264699, gain: 1.031809704257296, noise: 0.0072622981857886678}
        - {command: 0.32000000000000001, delay: 0.028218198077353009, tau: 0.11178180192264699, gain: 1.0043068670202044, noise: 0.0048592230804142666}
        - {command: 0.35999999999999999, delay: 0.030574558461882409, tau: 0.089425441538117573, gain: 0.92552834666437567, noise: 0.0065507143296476599}
        - {command: 0.40000000000000002, delay: 0.032930918846411805, tau: 0.0670690811535882, gain: 0.8616383183747528, noise: 0.0065833739629054706}
    roll:
      range: [-1, 0.99999999999999989]
      accel: 12.282647495158017
      points:
        - {command: 0.33300000000000002, delay: 0.015287279230941204, tau: 0.044712720769058786, gain: 0.94034154877066634, noise: 0.024517452236042816}
        - {command: 0.66700000000000004, delay: 0.014109099038676505, tau: 0.055890900961323486, gain: 0.86115453680178966, noise: 0.04813742902015742}
  posture:
    heights: [0.10000000000000001, 0.16, 0.22, 0.28000000000000003, 0.34000000000000002, 0.40000000000000002]
    rolls: [-1, -0.66666666666666663, -0.33333333333333331, 0, 0.33333333333333331, 0.66666666666666663, 1]
    joint_deviation: [4.1567851608355637, 3.6311838817509625, 3.3760842298451741, 3.3584535365760653, 3.9052445569074417, 4.1190228363197656, 4.6232593421013268, 3.5241593133531541, 2.8678394063544959, 2.4175415010462089, 2.4525743896014252, 2.9872978435191588, 3.3900884917109773, 3.7336113130066155, 2.9394253937863146, 2.1375386876467846, 1.5641234826823545, 1.611827948149414, 2.0343009134860082, 2.5371374797367441, 3.1014004403968092, 2.4741414040438721, 1.6864996057371204, 0.99277900492342108, 0.74327730571303874, 1.2492064090546662, 2.0535786878284146, 2.8951608473971571, 2.7616223435287068, 1.7742907257693563, 0.89101178507687617, 0.59122142720679205, 1.038718583825974, 1.8825016941844877, 2.4849909447889487, 3.5291411833666464, 3.5749226591247552, 1.2191951844267537, 0.74428615842793433, 1.2562045626403817, 2.0161386380396173, 2.5792959492075291]
    fall_rate: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.083333333333333329, 0.10416666666666667, 0, 0, 0, 0, 0, 0.45833333333333331, 0.020833333333333332, 0, 0, 0, 0, 0.125, 0.10416666666666667, 0.47916666666666669, 0.4375, 0.0625, 0, 0.1875, 0.16666666666666666, 0.25]
    height_reach: [0.1479985483213147, 0.36161940177591256]
    roll_reach: [-0.87132671531997152, 1.2038507539975016]
  roll_rate:
    rates: [0, 1, 2, 4, 8]
    fall_rate: [0.0062500000000000003, 0, 0, 0, 0]
    amplitude: 0.67000000000000004
  motion_estimate:
    error: [0.073, 0.065, 0.055, 0.021, 0.022]
    source: "the v7 student's last DAgger iteration (models/lowlevel/student-metrics.csv, motion_rmse/vx, vy, vz, h, roll)"

configs/train/navigation-student.yaml: |
  # the high-level student pi_H^S (SPEC §5, paper Sec. IV-B; issue #21): dagger from the shipped
  # teacher on its own roll-outs, on the body tier over the six training worlds. the student sees the
  # depth image, o_p^H, x_m_hat and the final goal; a cnn + gru estimates z_s, a backbone copied from
  # the teacher maps them to c. paper: 6 h, 128 robots on an rtx 4090; ours: <= 3 h on 2 cores.
  task: navigation
  algorithm: dagger
  num_envs: 64             # paper: 128
  iterations: 100000       # the wall cap below ends the run first
  seed: 0
  save_interval: 20
  save_minutes: 10
  torch_threads: 2          # 1 until 2026-12-23: openmp's spinning pool against the env's threads made the step 30x
                            # slower (docs/navigation-student.md); with its workers passive (main.cc) 2 gives +10 % samples/s
  max_wall_hours: 2.0       # issue #44: the re-distillation from the teacher v3, <= 2 h (the v2f student: 3 h)
  dagger:
    teacher: models/highlevel/teacher.safetensors
    steps_per_env: 32      # one chunk per iteration and the truncated-bptt length (3.2 s at 10 hz)
    beta_start: 1.0        # the teacher's command executed with probability beta_k = 0.9^k (ours)
    beta_decay: 0.9
    dataset_chunks: 24     # the aggregated dataset: the newest 24 chunks (49k steps)
    updates_per_iteration: 4   # gradient steps per iteration (ours)
    chunks_per_batch: 2        # chunks side by side in one step: 2 x 64 sequences of 32 steps
    learning_rate: 5.0e-4
    backbone_lr_scale: 0.1   # the backbone, a copy of the teacher's, learns 10x slower than the perception (ours)
    max_grad_norm: 1.0
    latent_weight: 1.0     # SPEC §5: ||c - c_hat||^2 + ||z_s - z_s_hat||^2, each term as the share of its
                           # label's variance left unexplained (the units of issue #19's low-level student)
    network:
      cnn: {channels: [16, 32, 32], kernels: [5, 3, 3], strides: [2, 2, 2], features: 64}   # ours
      memory: 64           # the gru's state (ours)
  env:                     # the teacher's task (its config's env section) with what the student needs over it:
    base: navigation-teacher-v3-visits.yaml:env   # the teacher v3's (issue #44): its problem draw, its time limit,
                           # and its visits channel, which the env writes into the teacher's state for its labels
    curriculum:            # no sub-goals: the teacher labels the student's roll-outs from the final goal,
      enabled: false       # as in its evaluation (issue #21); a new problem every episode
      radius: 0.1          # m: the goal is reached
    student:               # the student's observation o = (o_D, o_p^H, x_m_hat, p_g^B) (SPEC §5)
      enabled: true
      depth: [45, 80]      # px: the policy's input, the 180 x 320 render (configs/sense.yaml) area-resized
                           # 4x for 2 cores (ours; the paper's cnn reads 180 x 320: docs/navigation-student.md)
      augment: true        # paper §IV-D: random erasing, blur, noise; the mount offset per episode
      # x_m_hat is the tier's: on the body tier x_m + the low-level student's measured estimator rmse,
      # from the response file's motion_estimate (models/lowlevel/response.yaml; SPEC Departures 7), the
      # same source evaluation reads
    physics:               # issue #21, the gap between the tiers: a share of the robots in mujoco with the
      share: 0.0           # low-level student in the loop (their x_m_hat the estimator's, no added noise);
      dr: none             # 0.25 of 16 robots made a dagger iteration's collect ~20 % slower (2026-12-21)

configs/train/navigation-teacher-v3-visits.yaml: |
  # the teacher v3 with memory (issue #44 §5, a declared departure: SPEC Departures): v3's recipe, the
  # observation widened by a visits channel beside M_2.5D (the state count as the robot saw it this
  # episode, 1 - 1/sqrt(1 + visits) per 0.5 m cell at M_2.5D's 31 x 21 cells; sense/visit_counts.h),
  # read by M_2.5D's convolution as its second input channel. the paper's teacher has none: issue #44
  # asks for memory when the high-detour SR stays under 85 % at half the budget, measured against the
  # memoryless run at equal samples. it resumes v3's checkpoint (copy it into the run folder, then
  # --resume): every weight carries over, the channel's inputs start at zero weight (ppo.resume_widening),
  # so it starts as v3 acts; its optimiser starts afresh
  base: navigation-teacher-v3.yaml
  env:
    visit_channel: true
  ppo:
    unnormalized_slices: [map3d, map25d, visits25d]   # the channel is in [0, 1], as the maps
    resume_widening: [visits25d]
    network:
      spatial:
        slices: [map3d, map25d, visits25d]

configs/train/navigation-teacher-v3.yaml: |
  # the high-level teacher v3 (issue #44): v2f's network, worlds and tiers (navigation-teacher.yaml),
  # with a curriculum and a reward that pay for the way rather than the straight line:
  #  - PGCL per problem, as SPEC §5: each new problem starts at k = 1 (d = 1 m);
  #  - r1 = 5.0 per sub-goal reached, the table's weight itself, not times dt;
  #  - no progress term r11 (v1-v2f: 10 a metre towards the sub-goal in a straight line, which made the
  #    teacher greedy); measured better than r11 on the geodesic, with or without the gamma of shaping;
  #  - the training time-out is the evaluation's, 30 s + 8 s per metre of l (SPEC Departures 4);
  #  - new problems drawn with the detours weighted (problem_draw, a declared rule).
  # v3 fine-tunes the shipped v2f (models/highlevel/teacher-checkpoint.pt, iteration 2463): its
  # local skills stand (issue #44: 98.7 % SR with sub-goals every 3 m); its way-finding is retrained.
  # each choice was made on equal-sample fine-tunes from v2f (300 iterations, 3.7 M samples) measured
  # on the held-out train worlds 201-206 (docs/history/training-log.md, "v3").
  base: navigation-teacher.yaml
  max_wall_hours: 16.3     # v2f reached 2463 at 5.44 h of wall; + issue #44's 12 h, less the 1.1 h the
                           # recipe's six equal-sample variants took
  snapshot_interval: 200   # the exported policy kept every 200 iterations (2.5 M samples): the held-out curve
  ppo:
    gamma: 0.99
  env:
    time_per_m: 8.0        # s per metre of the shortest feasible path l: the evaluation's (SPEC §7, Departures 4)
    time_per_m_of: shortest_path
    problem_draw:          # ours (issue #44): the train worlds' problems over 1.3 x the straight line are 11 %
      detour_above: 1.3    # of those under 21 m; weighted 4 x they are about a third of the draws
      detour_weight: 4.0
    curriculum:
      level_scope: problem # SPEC §5: the level belongs to the problem, each new one starts at k = 1
    rewards:
      arrival_scaled_by_dt: false  # r1: 5.0 at each sub-goal (the table), not 5.0 x 0.1 s
      # no r11 (the table's 0): held-out SR 90.4 without it, 87.6 on the geodesic as d - d', 84.4 on
      # the geodesic as gamma d' - d (shaping), 86.6 for v2f (docs/history/training-log.md, "v3")
      r11_progress: 0.0

configs/train/navigation-teacher.yaml: |
  # the high-level teacher pi_H^T (SPEC §5, paper Sec. IV-B): ppo on the body tier over the six
  # training worlds, with path-guided curriculum and the state count (docs/navigation-teacher.md).
  # paper: 18 h, 1024 robots on an rtx 4090; ours: <= 6 h of training wall on 2 cores.
  # v2 (2026-12-18): proprio_noise and r12_backward, from scratch (docs/navigation-teacher.md, "v2")
  task: navigation
  num_envs: 512          # paper: 1024
  iterations: 20000        # the wall cap below ends the run first
  seed: 0
  save_interval: 50
  save_minutes: 10
  torch_threads: 2
  max_wall_hours: 6.0
  ppo:
    steps_per_env: 24      # rsl_rl num_steps_per_env
    epochs: 3              # rsl_rl's 5, traded for samples: on 2 cores the update costs 5x the body-tier roll-out
    minibatches: 4
    clip: 0.2
    clipped_value_loss: true
    value_coef: 1.0
    gamma: 0.99
    lambda: 0.95
    entropy_coef: 0.005
    learning_rate: 1.0e-3
    schedule: adaptive
    desired_kl: 0.01
    max_grad_norm: 1.0
    normalize_obs: true
    unnormalized_slices: [map3d, map25d]   # occupancy 0/1 and elevation in [-1, 1] m, as they are
    network:
      actor_hidden: [256, 128, 64]
      critic_hidden: [256, 128, 64]
      init_std: 0.3        # 0.5: the exploration's own rate penalties dominated (docs/navigation-teacher.md)
      spatial:             # z_s in R^32 from M_3D and M_2.5D (paper Fig. 3)
        slices: [map3d, map25d]
        shape3d: [14, 11, 11]
        shape2d: [31, 21]
        # M_3D: a 3d convolution whose kernels span the full height (3 x 3 x 11), run as a 2d
        # convolution with the 11 height cells as channels (docs/navigation-teacher.md)
        map3d: {channels: [16, 16], kernels: [3, 3], strides: [1, 2], features: 64}
        map25d: {channels: [8, 16, 16], kernels: [3, 3, 3], strides: [2, 2, 1], features: 64}
        latent: 32
  env:
    family: train          # six 20 x 20 m worlds (SPEC §2): the family's training_seeds
    bands: [2, 10, 10, 20, 20, 30]   # m, euclidean start-goal distance (the task sampler's rules, up to 30 m)
    problems_per_band: 60
    body: {dt: 0.1, substeps: 2, noise: true, margin: 0.0, falls: true}   # 10 hz (SPEC §5). v2: falls off until the return was
                                   # positive (iterations 1-411), then resumed with falls: true, the measured hazard. with falls
                                   # from the start, the early returns are negative and a fall ends them: v2's first try learnt
                                   # to fall (0.4 % of steps by iteration 90, success 1 % against the first run's 49 %)
    response_randomisation: 0.25   # delay, lag, gain, noise, reach each x U(0.75, 1.25) per episode
    time_base: 30.0        # s, + time_per_m per metre of the problem's path (SPEC Departures 4)
    time_per_m: 4.0
    desired_speed: [0.3, 1.2]      # r3's v_des ~ U (SPEC §5)
    # ours (legged_gym's noise_scales), v2: noise on the proprioceptive slots, drawn per step. on the
    # physics tier the trot shakes them (the oracle walking at the nominal posture: roll and pitch std
    # 0.02 rad, roll and pitch rates 0.28 and 0.22 rad/s, vz 0.05 m/s, over 10 hz steps); the body
    # tier's are smooth (the first teacher saw a pitch-rate std of 0.026 rad/s), and zeroing them on
    # the physics tier turned its time-outs into arrivals (docs/navigation-teacher.md, "v2")
    proprio_noise:
      roll_pitch: 0.04                     # rad
      angular_velocity: [0.4, 0.4, 0.2]    # rad/s
      linear_velocity: [0.1, 0.1, 0.1]     # m/s
    count_cell: 0.5        # m, the state count's cell
    count_scope: episode
    # r8's surrogate ||q - q0||^2: the low level's measured steady deviation at the achieved (h, roll)
    # (response.yaml's posture table, `hipan eval locomotion --calibrate-posture`); without a table,
    # the estimate a_h (h - 0.30)^2 + a_r roll^2 (docs/navigation-teacher.md)
    posture_cost_measured: true
    posture_cost_height: 180.0
    posture_cost_roll: 4.0
    curriculum:            # pgcl (SPEC §5)
      enabled: true
      spacing: 1.0         # m: d = k metres at level k
      radius: 0.1          # m: a sub-goal is reached
      consistent_successes: 2
      demotion: 1
      max_failures: 3
      level_scope: robot   # v1-v2f's: the level carried to the robot's next problem (a departure; issue #44
                           # measures the paper's `problem`, each new problem at k = 1, against it)
    rewards:               # the table (configs/rewards/navigation.yaml, SPEC §5) with what this run changes
      scale_by_dt: true    # every term x 0.1 s (legged_gym's convention; docs/navigation-teacher.md)
      # ours, not in the table (docs/navigation-teacher.md): potential-based progress towards the
      # observed sub-goal, per metre. at 0 or 2.5 no robot reached a goal in 1.5e5 samples
      r11_progress: 10.0
      # ours, v2: the backward speed, per m/s. the first teacher walked backwards most of the time
      # (the body tier's response is the same both ways); its maps see 1 m behind against 2 m ahead,
      # and the student's camera looks ahead only (docs/navigation-teacher.md, "v2")
      r12_backward: -4.0
      # ours, 2026-12-22: r13_fall, a fall on the step that ends the episode in one, stays the table's 0
      # for v2 as shipped; the v2f fine-tune runs with --set env.rewards.r13_fall=-50 (docs/navigation-teacher.md, "r13")

