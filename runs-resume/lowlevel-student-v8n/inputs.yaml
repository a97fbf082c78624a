/work/main/configs/rewards/locomotion.yaml: |
  # the low level's reward table (paper Sec. IV-A, its low-level reward table; SPEC §4): the one place
  # these weights are written. LocoRewardConfig starts from this file; a run's `env.rewards` section
  # lists only what it changes (configs/train/locomotion-*.yaml), and its config.yaml records them all.
  r1_velocity: 0.4           # exp(-||[vx, vy]^c - v_B,xy|| / 0.25)
  r2_yaw_rate: 0.2           # exp(-|wz^c - w_B,z| / 0.25)
  r3_height: 0.2             # exp(-|h^c - h_B| / 0.0025)
  r4_roll: 0.2               # exp(-|roll^c - roll_B| / 0.05)
  sigma: [0.25, 0.25, 0.0025, 0.05]   # r1..r4's kernels
  r5_action_rate: -1.0e-2    # ||a_t - a_{t-1}||^2
  r6_smooth_action: -0.1     # ||a_t - 2 a_{t-1} + a_{t-2}||^2
  r7_orientation: -0.5       # |pitch|
  r8_body_velocity: 1.0      # w8 |v_z|^2 + w9 ||w_xy||^2 (the weights inside)
  w8: -0.2
  w9: -1.0e-3
  r9_smooth_joint: 1.0       # w10 ||qdot||^2 + w11 ||qddot||^2
  w10: -1.0e-4
  w11: -2.0e-7
  r10_torque: -1.0e-4        # ||tau||^2
  r11_joint_limit: -10.0     # 1[any joint beyond its limit]
  r12_collision: -10.0       # 1[robot collides with the environment]
  r13_feet_air_time: 0.0     # ours (legged_gym's feet_air_time), not in the table: off

/work/main/configs/sim/domain_randomization.yaml: |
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

/work/main/configs/sim/sim.yaml: |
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

/work/main/configs/sim/training.yaml: |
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

configs/train/locomotion-student.yaml: |
  # the low-level student pi_L^S (SPEC §4): dagger on the student's own roll-outs, labelled by the
  # shipped teacher; o = [o_p^50, c], a domain estimator o_p^50 -> z_d_hat, a motion estimator
  # o_p^10 -> x_m_hat and the teacher's backbone form (initialised from it). sized for the issue's
  # 1 h on 2 cores (docs/history/training-log.md, "low-level student"); the paper: 2 h, 300 robots, rtx 4090.
  # v8's (issue #45): the v8 teacher's env (the obstacle column, the train-contact shoves, its reward),
  # 1 h 30 min, on the teacher shipped in models/lowlevel/ (scripts/ship-lowlevel teacher first)
  task: locomotion
  algorithm: dagger
  num_envs: 256
  iterations: 3000
  seed: 1
  save_interval: 25
  save_minutes: 10
  torch_threads: 1
  max_wall_hours: 1.5      # issue #45's budget for the v8 student (v7's: 1.0)
  dagger:
    teacher: models/lowlevel/teacher.safetensors
    steps_per_env: 24
    beta_start: 1.0        # teacher actions executed with probability beta_k = beta_start * decay^k
    beta_decay: 0.8
    dataset_size: 100000   # the newest ~16 iterations of samples
    updates_per_iteration: 4
    minibatch: 2048
    learning_rate: 1.0e-3
    max_grad_norm: 1.0
    latent_weight: 1.0     # SPEC §4: ||a - a_hat||^2 + ||z_d - z_d_hat||^2 + ||x_m - x_m_hat||^2
    motion_weight: 1.0
    loss_scale: variance   # v8 (issue #19): each term the share of its label's variance left unexplained,
                           # averaged over its channels; v7's "raw" weighed the action 16x (raw output,
                           # not dq) and x_m in the teacher's normalised units (docs/history/training-log.md)
    motion_channels: [vx, vy, vz, h, roll]   # x_m = [v_B^B, h_B, roll]: names for metrics.csv
    network:
      motion_history: 10            # o_p^10 -> x_m_hat
      domain_hidden: [256, 128]     # o_p^50 -> z_d_hat
      motion_hidden: [128, 64]
  env:
    sim_config: sim/training.yaml    # issue #18: the legs against the heightfield in closed form (docs/simulation.md)
    domain_randomization: train-contact  # SPEC §6 train preset, pushes every 10 s, and the teacher's shoves (issue #45)
    height_scan: ground              # the teacher's x_d, as it trained (issue #45; v7's teacher: surface)
    episode_s: 20.0
    resample_s: 10.0
    min_period_s: 2.0
    action_clip: 10.0
    target_margin: 0.1               # rad: pd targets kept inside the joint range (ours; docs/history/training-log.md, "v6")
    spawn_jitter: 0.5
    terrain:
      flat: false
      seed: 1
      levels: 6
      types: [flat, slope, stairs_up, stairs_down, holes, obstacles]   # paper §IV-D: stairs, holes, slopes, flat;
                                     # ours (issue #45): the teacher's obstacle column
      obstacles:                     # as configs/train/locomotion-teacher.yaml
        walls: [2, 4]
        wall_length: [0.8, 2.0]
        wall_thickness: 0.15
        wall_height: 0.5
        posts: [2, 6]
        bar_clearance: [0.40, 0.30]
        bar_length: 2.0
      tile_size: 5.0
      border: 3.0
      resolution: 0.1                # m (legged_gym's horizontal_scale); v1-v7: 0.05. issue #18 (docs/simulation.md)
      platform: 1.6
      roughness_max: 0.04
      slope_max: 0.35
      step_height: [0.04, 0.16]
      step_width: 0.30
      hole_fraction: [0.05, 0.35]
      hole_size: 0.30
      hole_depth: 0.30
      curriculum: true
      max_init_level: 1
    student_history: 50              # o = [o_p^50, c] (SPEC §4)
    gait:                            # the teacher's gait prior (its actions are residuals on it)
      from: models/lowlevel/teacher.safetensors
    commands:                        # uniform over the ranges the teacher's curriculum reached
      ranges_from: models/lowlevel/teacher.safetensors
      standing_share: 0.1            # ours (Isaac Lab's rel_standing_envs): 10 % of commands stand,
                                     # planar zero, posture drawn, so the teacher labels stands too
                                     # (the teacher's share; docs/history/training-log.md, "v7")
      curriculum: false
      weight_step: 0.2
      posture_gate: 0.25
      vx:   {range: [-1.5, 1.5], bins: 7, start: 0.0,  tolerance: 0.2}
      vy:   {range: [-1.0, 1.0], bins: 5, start: 0.0,  tolerance: 0.2}
      wz:   {range: [-1.5, 1.5], bins: 7, start: 0.0,  tolerance: 0.3}
      h:    {range: [0.1, 0.4],  bins: 6, start: 0.28, tolerance: 0.03}
      roll: {range: [-1.0, 1.0], bins: 9, start: 0.0,  tolerance: 0.1}
    rewards:                         # the table (configs/rewards/locomotion.yaml, SPEC §4) with what this run changes
      # dagger does not train on the reward: it is logged as the return, so the weights are the
      # teacher's (the table's four tracking weights x 2.5; docs/history/training-log.md, "v7")
      r1_velocity: 2.0               # the v8m teacher's (configs/train/locomotion-teacher.yaml)
      r2_yaw_rate: 1.0
      r3_height: 1.0
      r4_roll: 0.5
      sigma: [0.25, 0.25, 0.01, 0.05]
      squared_tracking_kernels: true
      squared_posture_kernels: true  # departure: r3, r4 as exp(-err^2/sigma); the table's exp(-|err|/0.0025)
                                     # gives no signal beyond ~1 cm (docs/history/training-log.md)
      scale_by_dt: true              # legged_gym: every term times dt
      only_positive: true            # legged_gym: the sum is clipped at 0
      penalty_start: 0.05            # penalty curriculum (Hwangbo et al. 2019): r5..r12 scaled by k,
      penalty_decay: 0.997           # k <- k^0.997 per 24 steps; our addition (docs/history/training-log.md)

