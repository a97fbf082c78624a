# `hipan eval locomotion --scenarios` (issue #45; docs/TRAINING.md, "The low level"): what a navigator
# does near walls, scripted. Flat ground, a wall and a bar; each case's robots start where the case
# puts them (x, y jittered by `jitter`, the heading by `jitter_yaw`), stand `settle_s` in the case's
# posture, then hold its command for `seconds`, wz steering them along the case's line. The
# randomisation is --dr's (test by default), its pushes off: a fall here is the contact's or the
# walker's own (the open-ground case tells which). None of these numbers is the paper's (it has no
# such test).
robots: 32             # per case
seconds: 8.0           # s the case's command is held after the settle
settle_s: 1.0          # s standing in the case's posture first
speed: 0.5             # m/s forward (issue #45: walking at 0.5 m/s into a wall)
jitter: 0.05           # m, uniform on x and y at the start
jitter_yaw: 3.0        # deg, uniform on the heading
heading_gain: 2.0      # rad/s per rad: wz steers the robot onto the case's line, as a navigator would (a
max_turn: 0.5          # rad/s            walker's yaw and sideways drift alone take it off the wall);
lookahead: 0.4         # m                the bound on |wz|; the heading aims this far ahead on the line;
heading_integral: 1.0  # rad/s per rad s  the integral term takes out the walker's yaw bias (v7: ~0.2 rad/s)
wall:                  # walking into a wall: the heading's angle to the wall's normal, one case each
  angles: [0.0, 30.0, 60.0]   # deg
  distance: 1.0        # m from the body's front (RobotShape half_length) to the wall's face
brush:                 # brushing along it: parallel to the wall, the body's side `clearance` from its face
  clearance: 0.1       # m (issue #45)    at the start, then steered onto a line `press` into the wall,
  press: 0.05          # m                so the shoulder meets it and is pressed along it
bar:                   # crouching under a bar while walking
  underside: 0.3       # m above the ground (issue #45)
  height_command: 0.20 # m, h: the trunk's top (h + 0.058, reference/unitree-go1.md) 4 cm under it
  distance: 1.0        # m from the body's front to the bar
  depth: 0.2           # m, the bar's extent along the walk
