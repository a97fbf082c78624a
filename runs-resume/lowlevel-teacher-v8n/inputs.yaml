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

configs/train/locomotion-teacher.yaml: |
  # the low-level teacher pi_L^T (SPEC §4): ppo on the terrain curriculum with the grid-adaptive
  # command curriculum. sized for 2 cpu cores (docs/history/training-log.md, "low-level teacher"); the paper
  # trained 12 h with 4096 robots on an rtx 4090. this is v8n (issue #45; v7's: models/lowlevel/
  # teacher-config.yaml; v8i's to v8m's: this file in git): v8m resumed with r11 counting a joint past
  # its stop by more than 0.02 rad (v8m sat instead of crouching: a level crouch puts the calves on
  # their stops). v8m was v8l with r3 x 2 on a 4x wider kernel (v8l did not crouch). v8l was: v8k resumed (the mirror as a loss on
  # the action mean, promotion by the walk along the command, r1 and r2 squared with r1 x 2) with
  #  - the std's ceiling a projection (v8h-v8k's clamp froze the std at 1.0: no gradient above it),
  #  - r2 x 2 (v8k barely turned: v7's turn earns +12 % over standing under v8k's reward, +26 % under this),
  #  - contact: a sixth terrain column of walls, posts and a bar at crouch height; the trunk may touch
  #    them (configs/sim/training.yaml); shoves of a wall's size (configs/sim/domain_randomization.yaml,
  #    train-contact); the height scan of the ground alone (docs/history/training-log.md, "v8l", "v8m")
  task: locomotion
  num_envs: 256
  iterations: 20000
  seed: 0
  save_interval: 50
  save_minutes: 10
  torch_threads: 1          # 2 threads measured slower (contention with the env pool)
  max_wall_hours: 4.95    # the clock runs on from v8k's 57 min: issue #45's 4 h teacher budget on top
  ppo:                     # rsl_rl's legged_gym defaults unless noted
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
    update_threads: 2        # ours: 2 was 2.2x slower than 1 in the update (2026-12-17) while openmp's idle workers
                             # spun; passive (main.cc) 0.59 s against 1's 0.64 (2026-12-23, docs/PERFORMANCE.md)
    symmetry:                # rsl_rl's symmetry_cfg (v8): left-right mirrored samples in every update
      augmentation: false    # v8i: off. with it, mirrored samples far from the policy's mean either widen
                             # the std (rsl_rl's old log-probability: v8f) or, with their own
                             # (old_log_prob: mirrored), blow their ratio up once the std is capped: v8h's
                             # loss went to nan at 20.4 M samples (docs/history/training-log.md, "v8h")
      mirror_loss: 0.2       # v8i: the mirror as a loss on the mean, mse(mean(M s), M mean(s)), instead
                             # (v7 turned left at +0.13 to +0.27 rad/s: docs/history/training-log.md)
    network:
      actor_hidden: [256, 128, 64]     # the backbone: (o_p, c, x_m, z_d) -> a
      critic_hidden: [256, 128, 64]
      init_std: 1.0
      max_std: 1.0                   # v8h, v8i: the std's ceiling; v8f's and v8g's rear calves' grew to ~6 while the
                                     # other joints' stayed at 0.6-0.9 (docs/history/training-log.md, "v8h")
      encoder_slices: [domain, height_scan]  # x_d -> z_d
      encoder_hidden: [128, 64]
      latent: 32                             # z_d in R^32 (paper §IV-A)
  env:
    sim_config: sim/training.yaml    # issue #18: the legs against the heightfield in closed form (docs/simulation.md)
    domain_randomization: train-contact  # SPEC §6 train preset, pushes every 10 s, and shoves (issue #45)
    height_scan: ground              # issue #45: x_d's scan of the ground, not the boxes' tops (legged_gym's)
    episode_s: 20.0
    resample_s: 10.0
    min_period_s: 2.0
    action_clip: 10.0
    target_margin: 0.1               # rad: pd targets kept inside the joint range (ours; docs/history/training-log.md, "v6")
    spawn_jitter: 0.5
    random_initial_age: false        # rsl_rl's init_at_random_ep_len: off since v8f (every run with it lost its terrain level; docs/history/training-log.md)
    terrain:
      flat: false
      seed: 1
      levels: 6
      types: [flat, slope, stairs_up, stairs_down, holes, obstacles]   # paper §IV-D: stairs, holes, slopes, flat;
                                     # ours (issue #45): obstacles, the contact a navigator makes near walls
      obstacles:                     # per tile, from level 0 to level 5 (world/terrain.h)
        walls: [2, 4]
        wall_length: [0.8, 2.0]      # m
        wall_thickness: 0.15
        wall_height: 0.5
        posts: [2, 6]
        bar_clearance: [0.40, 0.30]  # m: the bar's underside; the scenario's bar is at 0.30 (configs/locomotion-scenarios.yaml)
        bar_length: 2.0
      tile_size: 5.0
      border: 3.0
      resolution: 0.1                # m (legged_gym's horizontal_scale); v1-v8i: 0.05. issue #18: 1.28x the roll-out (docs/simulation.md)
      platform: 1.6
      roughness_max: 0.04
      slope_max: 0.35
      step_height: [0.04, 0.16]
      step_width: 0.30
      hole_fraction: [0.05, 0.35]
      hole_size: 0.30
      hole_depth: 0.30
      curriculum: true
      progress: along_command        # v8g: promotion counts the walk along the command, not the sway (v8f: path)
      max_init_level: 1
    gait:                            # ours: the action is a residual on an open-loop trot steered by c
      enabled: true                  # (docs/history/training-log.md, "v6": without it no run found a gait in 1-4 M samples)
      frequency: 2.0                 # hz (docs/simulation.md, "The open-loop trot")
      calf: 1.1                      # rad of calf fold at mid-swing (v8 first run: 1.3, its walk went: docs/history/training-log.md)
      stride: 1.0                    # rad of thigh swing per m/s
      lateral: 0.0                   # sideways is left to the policy
      turn: 0.13                     # m
      max_swing: 0.6                 # rad, v7's: v8 and v8b had 0.9 (1.1 m/s open loop at 1 m/s) and their walk
                                     # went (docs/history/training-log.md, "v8"); v8d restarts from v7's prior
      full_speed: 0.2                # m/s: full foot lift from here; none when standing still
      full_yaw: 0.4                  # rad/s
    commands:                        # SPEC §3 ranges; the grid of the grid-adaptive curriculum
      curriculum: true
      standing_share: 0.1            # ours (Isaac Lab's rel_standing_envs): 10 % of commands stand,
                                     # planar zero, posture drawn; v7 from iteration 1437 (docs/history/training-log.md)
      weight_step: 0.2
      posture_gate: 0.25             # higher planar speeds open once 25 % of the posture cells are mastered
      initial_planar_bins: 1         # the planar cells next to the start (|vx| < 0.64, |vy| < 0.6, |wz| < 0.64)
                                     # are open from the beginning (docs/history/training-log.md: the first run never walked)
      vx:   {range: [-1.5, 1.5], bins: 7, start: 0.0,  tolerance: 0.2}
      vy:   {range: [-1.0, 1.0], bins: 5, start: 0.0,  tolerance: 0.2}
      wz:   {range: [-1.5, 1.5], bins: 7, start: 0.0,  tolerance: 0.3}
      h:    {range: [0.1, 0.4],  bins: 6, start: 0.28, tolerance: 0.03}
      roll: {range: [-1.0, 1.0], bins: 9, start: 0.0,  tolerance: 0.1}
    rewards:                         # the table (configs/rewards/locomotion.yaml, SPEC §4) with what this run changes
      # the four tracking terms are the table's weights x 2.5 (0.4, 0.2, 0.2, 0.2), so their ratios are
      # the paper's and only tracking against the penalties changed. v6 raised r3 alone from iteration
      # 1776 (standing crouches held 5 cm high) and its forward speed fell from 0.47 to 0.36 m/s at a
      # 0.5 m/s command; v7 scales all four (docs/history/training-log.md, "v7")
      r1_velocity: 2.0               # v8k: twice the table's ratio to r2-r4 (see squared_tracking_kernels)
      r2_yaw_rate: 1.0               # v8l: x 2, r2's pull restored (hipan eval reward-margin --turns; docs/history/training-log.md "v8l")
      r3_height: 1.0                 # v8m: x 2, and its kernel 4x wider (sigma below): v8l did not crouch (a 0.20 m
                                     # command held 0.276); under v8l's r3 v7's crouch to 0.12 m earns -1 % against
                                     # walking tall, under v8m's +16 % (hipan eval reward-margin --heights)
      sigma: [0.25, 0.25, 0.01, 0.05]  # r1..r4's kernels (configs/rewards/locomotion.yaml); v8m: r3's 0.0025 -> 0.01,
                                     # e^(-e^2/sigma) pays a crouch from 10 cm off (0.0025: from 5 cm) and loses
                                     # about as much as before at 3 cm (0.09 x 1.0 against 0.30 x 0.5)
      r4_roll: 0.5
      joint_limit_tolerance: 0.02    # v8n, departure: r11 counts a joint over 0.02 rad past its range (the table: any
                                     # excess). a crouch's calf rests on its stop and the soft limit lets it past by
                                     # less than 0.02: v7 crouched standing to 0.16 m hit r11 in 16 % of steps,
                                     # 0.12 m in 75 % (margin -70 % against standing tall; with 0.02: none, +21 %)
      # r13_feet_air_time stays the table's 0 (ours, legged_gym's feet_air_time): off since the gait
      # prior, whose 2 hz trot's touch-downs its 0.5 s target pays negatively
      air_time_target: 0.5           # s, r13's touch-down target (SPEC Departures 7, legged_gym's)
      air_time_min_command: 0.1      # m/s, r13 pays nothing below this planar command (legged_gym's)
      squared_tracking_kernels: true # v8k, departure: r1, r2 as exp(-err^2/sigma) (legged_gym's); under the table's
                                     # exp(-|err|/0.25) standing beats v7's walk at 1 m/s (-9 % flat, -20 % terrain);
                                     # squared with r1 x 2: the walk +20 to +46 % (hipan eval reward-margin)
      squared_posture_kernels: true  # departure: r3, r4 as exp(-err^2/sigma); the table's exp(-|err|/0.0025)
                                     # gives no signal beyond ~1 cm (docs/history/training-log.md)
      scale_by_dt: true              # legged_gym: every term times dt
      only_positive: true            # legged_gym: the sum is clipped at 0
      penalty_start: 0.05            # penalty curriculum (Hwangbo et al. 2019): r5..r12 scaled by k,
      penalty_decay: 0.997           # k <- k^0.997 per 24 steps; our addition (docs/history/training-log.md)

