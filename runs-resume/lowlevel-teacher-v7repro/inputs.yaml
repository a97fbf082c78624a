/tmp/v7repro.yaml: |
  task: locomotion
  num_envs: 256
  iterations: 6000
  seed: 0
  save_interval: 50
  save_minutes: 10
  torch_threads: 1
  max_wall_hours: 3.0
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
    network:
      actor_hidden: [256, 128, 64]
      critic_hidden: [256, 128, 64]
      init_std: 1.0
      encoder_slices: [domain, height_scan]
      encoder_hidden: [128, 64]
      latent: 32
  env:
    sim_config: sim/reference.yaml
    domain_randomization: train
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
      types: [flat, slope, stairs_up, stairs_down, holes]
      tile_size: 5.0
      border: 3.0
      resolution: 0.05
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
    rewards:
      r1_velocity: 1.0
      r2_yaw_rate: 0.5
      r3_height: 0.5
      r4_roll: 0.5
      r5_action_rate: -1.0e-2
      r6_smooth_action: -0.1
      r7_orientation: -0.5
      r8_body_velocity: 1.0
      w8: -0.2
      w9: -1.0e-3
      r9_smooth_joint: 1.0
      w10: -1.0e-4
      w11: -2.0e-7
      r10_torque: -1.0e-4
      r11_joint_limit: -10.0
      r12_collision: -10.0
      r13_feet_air_time: 0.0
      sigma: [0.25, 0.25, 0.0025, 0.05]
      squared_posture_kernels: true
      scale_by_dt: true
      only_positive: true
      penalty_start: 0.05
      penalty_decay: 0.997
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

/work/main/configs/sim/reference.yaml: |
  # the reference for `hipan bench physics` (issue #18): sim.yaml's settings as they were up to
  # 2026-12-17, under which low-level v1-v7 trained. not used for training or evaluation.
  solver:
    timestep: 0.005      # s; legged_gym's dt (reference/unitree-go1.md)
    cone: elliptic
    impratio: 100
    iterations: 20
    solver: Newton       # every key spelled out: the code's defaults are sim.yaml's now
    tolerance: 1.0e-8
    collisions: all
    box_bodies: false
  decimation: 4          # 50 hz policy (SPEC §4)
  max_joint_velocity: 100.0   # beyond this the state counts as unstable
  falls:
    min_height: 0.05     # m, trunk above the ground
    roll_margin: 0.8     # rad beyond the band from upright (0) to the commanded roll
    max_pitch: 1.0       # rad
    trunk_contact: true

