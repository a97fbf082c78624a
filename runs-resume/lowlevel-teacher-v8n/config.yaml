task: locomotion
num_envs: 256
iterations: 20000
seed: 0
save_interval: 50
save_minutes: 10
torch_threads: 1
max_wall_hours: 4.95
ppo:
  steps_per_env: 24
  epochs: 5
  minibatches: 4
  clip: 0.2
  value_coef: 1.0
  gamma: 0.99
  lambda: 0.95
  entropy_coef: 0.01
  learning_rate: 1.0e-3
  schedule: adaptive
  desired_kl: 0.01
  max_grad_norm: 1.0
  update_threads: 2
  symmetry:
    augmentation: false
    mirror_loss: 0.2
    old_log_prob: original
  network:
    actor_hidden: [256, 128, 64]
    critic_hidden: [256, 128, 64]
    init_std: 1.0
    max_std: 1.0
    encoder_slices: [domain, height_scan]
    encoder_hidden: [128, 64]
    latent: 32
  clipped_value_loss: true
  critic_warmup: 0
  init_policy: ""
  normalize_obs: true
  resume_widening: []
  unnormalized_slices: []
env:
  sim_config: sim/training.yaml
  domain_randomization: train-contact
  height_scan: ground
  episode_s: 20.0
  resample_s: 10.0
  min_period_s: 2.0
  action_clip: 10.0
  target_margin: 0.1
  spawn_jitter: 0.5
  random_initial_age: false
  terrain:
    flat: false
    seed: 1
    levels: 6
    types: [flat, slope, stairs_up, stairs_down, holes, obstacles]
    obstacles:
      walls: [2, 4]
      wall_length: [0.8, 2.0]
      wall_thickness: 0.15
      wall_height: 0.5
      posts: [2, 6]
      bar_clearance: [0.40, 0.30]
      bar_length: 2.0
    tile_size: 5.0
    border: 3.0
    resolution: 0.1
    platform: 1.6
    roughness_max: 0.04
    slope_max: 0.35
    step_height: [0.04, 0.16]
    step_width: 0.30
    hole_fraction: [0.05, 0.35]
    hole_size: 0.30
    hole_depth: 0.30
    curriculum: true
    progress: along_command
    max_init_level: 1
  gait:
    enabled: true
    frequency: 2.0
    calf: 1.1
    stride: 1.0
    lateral: 0.0
    turn: 0.13
    max_swing: 0.6
    full_speed: 0.2
    full_yaw: 0.4
    from: ""
  commands:
    curriculum: true
    standing_share: 0.1
    weight_step: 0.2
    posture_gate: 0.25
    initial_planar_bins: 1
    vx: {range: [-1.5, 1.5], bins: 7, start: 0.0, tolerance: 0.2}
    vy: {range: [-1.0, 1.0], bins: 5, start: 0.0, tolerance: 0.2}
    wz: {range: [-1.5, 1.5], bins: 7, start: 0.0, tolerance: 0.3}
    h: {range: [0.1, 0.4], bins: 6, start: 0.28, tolerance: 0.03}
    roll: {range: [-1.0, 1.0], bins: 9, start: 0.0, tolerance: 0.1}
    mastered_weight: 1
    ranges_from: ""
  rewards:
    r1_velocity: 2.0
    r2_yaw_rate: 1.0
    r3_height: 1.0
    sigma: [0.25, 0.25, 0.01, 0.05]
    r4_roll: 0.5
    joint_limit_tolerance: 0.02
    air_time_target: 0.5
    air_time_min_command: 0.1
    squared_tracking_kernels: true
    squared_posture_kernels: true
    scale_by_dt: true
    only_positive: true
    penalty_start: 0.05
    penalty_decay: 0.997
    r10_torque: -0.0001
    r11_joint_limit: -10
    r12_collision: -10
    r13_feet_air_time: 0
    r5_action_rate: -0.01
    r6_smooth_action: -0.10000000000000001
    r7_orientation: -0.5
    r8_body_velocity: 1
    r9_smooth_joint: 1
    w10: -0.0001
    w11: -1.9999999999999999e-07
    w8: -0.20000000000000001
    w9: -0.001
  dr_file: ""
  student_history: 0
algorithm: ppo
snapshot_interval: 0
