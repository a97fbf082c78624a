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
