task: navigation
algorithm: dagger
num_envs: 64
iterations: 100000
seed: 0
save_interval: 20
save_minutes: 10
torch_threads: 1
max_wall_hours: 3.0
dagger:
  teacher: models/highlevel/teacher.safetensors
  steps_per_env: 32
  beta_start: 1.0
  beta_decay: 0.9
  dataset_chunks: 24
  updates_per_iteration: 4
  chunks_per_batch: 2
  learning_rate: 5.0e-4
  backbone_lr_scale: 0.1
  max_grad_norm: 1.0
  latent_weight: 1.0
  network:
    cnn: {channels: [16, 32, 32], kernels: [5, 3, 3], strides: [2, 2, 2], features: 64}
    memory: 64
env:
  family: train
  bands: [2, 10, 10, 20, 20, 30]
  problems_per_band: 60
  body: {dt: 0.1, substeps: 2, noise: true, margin: 0.0, falls: true}
  response_randomisation: 0.25
  time_base: 30.0
  time_per_m: 4.0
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
    enabled: false
    radius: 0.1
  student:
    enabled: true
    depth: [45, 80]
    augment: true
    motion_noise: [0.073, 0.065, 0.055, 0.021, 0.022]
  physics:
    share: 0.5
    dr: none
  rewards:
    scale_by_dt: true
    r1_goal_arrival: 5.0
    r2_state_count: 0.5
    r3_desired_speed: 0.25
    r4_command_rate: -0.1
    r5_smooth_command: -0.1
    r6_tracking_error: -0.2
    r7_body_velocity: -0.1
    r8_nominal_posture: -0.04
    r9_command_limit: -2.5
    r10_collision: -2.5
    r11_progress: 10.0
