# the high level's reward table (paper Sec. IV-B, its high-level reward table; SPEC §5): the one place
# these weights are written. NavRewardConfig starts from this file; a run's `env.rewards` section
# lists only what it changes (configs/train/navigation-*.yaml), and its config.yaml records them all.
r1_goal_arrival: 5.0       # 1[||p_gs - p_B|| < 0.1 m]
r2_state_count: 0.5        # 1 / sqrt(eta(p_B,xy))
r3_desired_speed: 0.25     # exp(-|v_des - ||v_B,xy||| / 0.3)
speed_sigma: 0.3           # r3's kernel, m/s
r4_command_rate: -0.1      # ||c_t - c_{t-1}||^2
r5_smooth_command: -0.1    # ||c_t - 2 c_{t-1} + c_{t-2}||^2
r6_tracking_error: -0.2    # ||c - [v_x, v_y, w_z, h_B, roll_B]||
r7_body_velocity: -0.1     # |v_z|^2 + ||w_xy||^2
r8_nominal_posture: -0.04  # ||q - q0||^2
r9_command_limit: -2.5     # 1[any command beyond its limit]
r10_collision: -2.5        # 1[collision]
# ours, not in the table: off unless a run turns them on (docs/navigation-teacher.md)
r11_progress: 0.0          # potential-based progress towards the observed sub-goal, per metre
r12_backward: 0.0          # the backward speed, per m/s
r13_fall: 0.0              # a fall, on the step that ends the episode in one
