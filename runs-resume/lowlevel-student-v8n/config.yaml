task: locomotion
algorithm: dagger
num_envs: 256
iterations: 3000
seed: 1
save_interval: 25
save_minutes: 10
torch_threads: 1
max_wall_hours: 1.5
dagger:
  teacher: runs-resume/lowlevel-teacher-v8n/policy.safetensors
  steps_per_env: 24
  beta_start: 1.0
  beta_decay: 0.8
  dataset_size: 100000
  updates_per_iteration: 4
  minibatch: 2048
  learning_rate: 1.0e-3
  max_grad_norm: 1.0
  latent_weight: 1.0
  motion_weight: 1.0
  loss_scale: variance
  motion_channels: [vx, vy, vz, h, roll]
  network:
    motion_history: 10
    domain_hidden: [256, 128]
    motion_hidden: [128, 64]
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
    max_init_level: 1
    progress: path
  student_history: 50
  gait:
    from: models/lowlevel/teacher.safetensors
  commands:
    ranges_from: models/lowlevel/teacher.safetensors
    standing_share: 0.1
    curriculum: false
    weight_step: 0.2
    posture_gate: 0.25
    vx: {range: [-1.5, 1.5], bins: 7, start: 0.0, tolerance: 0.2}
    vy: {range: [-1.0, 1.0], bins: 5, start: 0.0, tolerance: 0.2}
    wz: {range: [-1.5, 1.5], bins: 7, start: 0.0, tolerance: 0.3}
    h: {range: [0.1, 0.4], bins: 6, start: 0.28, tolerance: 0.03}
    roll: {range: [-1.0, 1.0], bins: 9, start: 0.0, tolerance: 0.1}
    initial_planar_bins: 1
    mastered_weight: 1
  rewards:
    r1_velocity: 2.0
    r2_yaw_rate: 1.0
    r3_height: 1.0
    r4_roll: 0.5
    sigma: [0.25, 0.25, 0.01, 0.05]
    squared_tracking_kernels: true
    squared_posture_kernels: true
    scale_by_dt: true
    only_positive: true
    penalty_start: 0.05
    penalty_decay: 0.997
    air_time_min_command: 0.10000000000000001
    air_time_target: 0.5
    joint_limit_tolerance: 0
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
  random_initial_age: false
snapshot_interval: 0
