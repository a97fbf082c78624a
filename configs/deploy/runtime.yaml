# the on-board runtime (issue #48; deploy/runtime.h, docs/deployment.md): one robot, one thread,
# ticked at the pd command rate. the rates are the paper's (SPEC §4, §5); the rest is ours.
tick_hz: 200             # pd targets to the robot (the safety layer's rate)
low_level_every: 4       # ticks a low-level step: 50 Hz (SPEC §4)
high_level_every: 20     # ticks a high-level step: 10 Hz (SPEC §5)
goal_radius: 0.2         # m: the goal is reached (SPEC §7)
max_goal_distance: 30.0  # m: a farther goal is refused (the benchmark's longest task)
time_base: 30.0          # s: a goal's time limit, + time_per_m x its straight-line distance
time_per_m: 8.0          # s/m (the evaluation's 4 s/m counts the shortest path; a robot knows only the line)
odometry_stale_s: 0.2    # s: older odometry pauses the high level (a stand, the goal kept)
# safety: the bounds of configs/deploy/safety.yaml unless given here as a block
