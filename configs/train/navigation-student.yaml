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
max_wall_hours: 3.0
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
env:
  family: train          # six 20 x 20 m worlds (SPEC §2): the family's training_seeds
  bands: [2, 10, 10, 20, 20, 30]   # m, euclidean start-goal distance (the task sampler's rules, up to 30 m)
  problems_per_band: 60
  body: {dt: 0.1, substeps: 2, noise: true, margin: 0.0, falls: true}   # 10 hz (SPEC §5); falls: the measured hazard
  response_randomisation: 0.25   # delay, lag, gain, noise, reach each x U(0.75, 1.25) per episode
  time_base: 30.0        # s, + time_per_m per metre of the problem's path (SPEC Departures 4)
  time_per_m: 4.0
  desired_speed: [0.3, 1.2]      # r3's v_des ~ U (SPEC §5)
  # the teacher's v2 noise on the proprioceptive slots (configs/train/navigation-teacher.yaml): the
  # student reads the same slots from the physics tier's shaking trunk, and its labels come from the
  # teacher on the same noisy slots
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
  rewards:               # paper Table (high-level rewards)
    scale_by_dt: true    # every term x 0.1 s (legged_gym's convention; docs/navigation-teacher.md)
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
    # ours, not in the table (docs/navigation-teacher.md): potential-based progress towards the
    # observed sub-goal, per metre. at 0 or 2.5 no robot reached a goal in 1.5e5 samples
    r11_progress: 10.0
