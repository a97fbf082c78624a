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
