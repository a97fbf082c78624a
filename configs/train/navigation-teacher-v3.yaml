# the high-level teacher v3 (issue #44): v2f's network, worlds and tiers (navigation-teacher.yaml),
# with a curriculum and a reward that pay for the way rather than the straight line:
#  - PGCL per problem, as SPEC §5: each new problem starts at k = 1 (d = 1 m);
#  - r1 = 5.0 per sub-goal reached, the table's weight itself, not times dt;
#  - no progress term r11 (v1-v2f: 10 a metre towards the sub-goal in a straight line, which made the
#    teacher greedy); measured better than r11 on the geodesic, with or without the gamma of shaping;
#  - the training time-out is the evaluation's, 30 s + 8 s per metre of l (SPEC Departures 4);
#  - new problems drawn with the detours weighted (problem_draw, a declared rule).
# v3 fine-tunes the shipped v2f (models/highlevel/teacher-checkpoint.pt, iteration 2463): its
# local skills stand (issue #44: 98.7 % SR with sub-goals every 3 m); its way-finding is retrained.
# each choice was made on equal-sample fine-tunes from v2f (300 iterations, 3.7 M samples) measured
# on the held-out train worlds 201-206 (docs/history/training-log.md, "v3").
base: navigation-teacher.yaml
max_wall_hours: 16.3     # v2f reached 2463 at 5.44 h of wall; + issue #44's 12 h, less the 1.1 h the
                         # recipe's six equal-sample variants took
snapshot_interval: 200   # the exported policy kept every 200 iterations (2.5 M samples): the held-out curve
ppo:
  gamma: 0.99
env:
  time_per_m: 8.0        # s per metre of the shortest feasible path l: the evaluation's (SPEC §7, Departures 4)
  time_per_m_of: shortest_path
  problem_draw:          # ours (issue #44): the train worlds' problems over 1.3 x the straight line are 11 %
    detour_above: 1.3    # of those under 21 m; weighted 4 x they are about a third of the draws
    detour_weight: 4.0
  curriculum:
    level_scope: problem # SPEC §5: the level belongs to the problem, each new one starts at k = 1
  rewards:
    arrival_scaled_by_dt: false  # r1: 5.0 at each sub-goal (the table), not 5.0 x 0.1 s
    # no r11 (the table's 0): held-out SR 90.4 without it, 87.6 on the geodesic as d - d', 84.4 on
    # the geodesic as gamma d' - d (shaping), 86.6 for v2f (docs/history/training-log.md, "v3")
    r11_progress: 0.0
