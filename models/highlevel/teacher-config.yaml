task: navigation
num_envs: 512
iterations: 20000
seed: 0
save_interval: 50
save_minutes: 10
torch_threads: 2
max_wall_hours: 16.3
ppo:
  steps_per_env: 24
  epochs: 3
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
  unnormalized_slices: [map3d, map25d, visits25d]
  network:
    actor_hidden: [256, 128, 64]
    critic_hidden: [256, 128, 64]
    init_std: 0.3
    spatial:
      slices: [map3d, map25d, visits25d]
      shape3d: [14, 11, 11]
      shape2d: [31, 21]
      map3d: {channels: [16, 16], kernels: [3, 3], strides: [1, 2], features: 64}
      map25d: {channels: [8, 16, 16], kernels: [3, 3, 3], strides: [2, 2, 1], features: 64}
      latent: 32
    encoder_hidden:
      - 128
      - 64
    encoder_slices: []
    latent: 32
    max_std: 0
  resume_widening: [visits25d]
  critic_warmup: 0
  init_policy: ""
  update_threads: 0
env:
  family: train
  bands: [2, 10, 10, 20, 20, 30]
  problems_per_band: 60
  body: {dt: 0.1, substeps: 2, noise: true, margin: 0.0, falls: true, pitch_base: 0.376}
  response_randomisation: 0.25
  time_base: 30.0
  time_per_m: 8.0
  desired_speed: [0.3, 1.2]
  proprio_noise:
    roll_pitch: 0.04
    angular_velocity: [0.4, 0.4, 0.2]
    linear_velocity: [0.1, 0.1, 0.1]
  count_cell: 0.5
  count_scope: episode
  posture_cost_measured: true
  posture_cost_height: 180.0
  posture_cost_roll: 4.0
  curriculum:
    enabled: true
    spacing: 1.0
    radius: 0.1
    consistent_successes: 2
    demotion: 1
    max_failures: 3
    level_scope: problem
    max_level: 40
  rewards:
    scale_by_dt: true
    r11_progress: 0.0
    r12_backward: -4.0
    arrival_scaled_by_dt: false
    progress_gamma: 1
    progress_potential: euclidean
    r10_collision: -2.5
    r13_fall: 0
    r1_goal_arrival: 5
    r2_state_count: 0.5
    r3_desired_speed: 0.25
    r4_command_rate: -0.10000000000000001
    r5_smooth_command: -0.10000000000000001
    r6_tracking_error: -0.20000000000000001
    r7_body_velocity: -0.10000000000000001
    r8_nominal_posture: -0.040000000000000001
    r9_command_limit: -2.5
    speed_approach: 0
    speed_sigma: 0.29999999999999999
  time_per_m_of: shortest_path
  problem_draw:
    detour_above: 1.3
    detour_weight: 4.0
  visit_channel: true
  command_ranges:
    h:
      - 0.10000000000000001
      - 0.40000000000000002
    roll:
      - -1
      - 1
    vx:
      - -1.5
      - 1.5
    vy:
      - -1
      - 1
    wz:
      - -1.5
      - 1.5
  response_file: ""
snapshot_interval: 200
algorithm: ppo
