# the safety layer between the low level's pd targets and the robot (issue #48; deploy/safety.h,
# docs/deployment.md). Ours: the paper runs HiPAN on a Go1 but states no safety rules.
soft_start_s: 2.0        # s: from the measured joints to the nominal stance q0 before the policy acts
tilt_limit: 0.8          # rad: |roll| or |pitch| beyond it damps the joints (the robot lies down); latched
joints_stale_s: 0.02     # s: a joint state older than this holds the stance (the issue's 20 ms)
imu_stale_s: 0.02        # s: an imu sample older than this (20 ms)
depth_stale_s: 0.2       # s: a depth frame older than this (200 ms)
command_stale_s: 0.3     # s: the high level's command (10 Hz: three missed) or no low-level target
hold_s: 1.0              # s: the stance held, then damped (latched) if the inputs do not come back
target_margin: 0.05      # rad: pd targets this far inside the joint range (reference/unitree-go1.md)
max_target_rate: 10.0    # rad/s: a target's largest change (0.05 rad a 200 Hz tick)
torque_fraction: 1.0     # of the motors' limits (hip, thigh 23.7; calf 35.55 N m) the pd torque may reach
damp_kd: 1.0             # N m s / rad: the damping's gain, kp 0
dry_run: false           # true: compute everything, command nothing
