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
