task: navigation
algorithm: dagger
num_envs: 64
iterations: 100000
seed: 0
save_interval: 20
save_minutes: 10
torch_threads: 2
max_wall_hours: 2.0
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
    enabled: false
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
  student:
    enabled: true
    depth: [45, 80]
    augment: true
    sense_file: ""
  physics:
    share: 0.0
    dr: none
    dr_file: /work/main/configs/sim/domain_randomization.yaml
    low_level_steps: 5
    motion: /work/main/models/lowlevel/motion_estimator.safetensors
    pushes: false
    settle_s: 0.5
    sim_file: /work/main/configs/sim/sim.yaml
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
snapshot_interval: 0
