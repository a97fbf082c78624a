# `hipan eval locomotion --calibrate` (docs/body.md): how the low level's closed-loop response is
# measured for the body tier (SPEC Departures 2) and its posture table for r8 and the fall hazard
# (SPEC Departures 8). Flat ground; the step responses under --dr (test by default), the posture
# sweep with no randomisation.
step:
  rest_s: 2.0          # s at the nominal command before the step
  step_s: 4.0          # s followed after it; the steady state is its second half
  robots: 8            # per step, one batch
  sizes: [0.3333333333333333, 0.6666666666666666, 1.0]  # shares of the reached range, each side of nominal
  accel_margin: 1.5    # the acceleration bound: the mean response's steepest slope times this
posture:
  heights: [0.10, 0.16, 0.22, 0.28, 0.34, 0.40]          # m, the commanded grid
  rolls: [-1.0, -0.6666666666666666, -0.3333333333333333, 0.0, 0.3333333333333333, 0.6666666666666666, 1.0]  # rad
  robots: 8            # per grid cell
  hold_s: 6.0          # s each robot holds its cell's posture
  settle_s: 2.0        # s after a (re)start before the joints are measured
  stand_share: 0.25    # of the robots stand; the others walk and turn at random moderate speeds:
  vx: [-0.3, 0.8]      # m/s
  wz: [-1.0, 1.0]      # rad/s
roll_rate:             # the roll-rate sweep (`--calibrate-roll-rate`): what changing the roll costs in falls
  rates: [0.0, 1.0, 2.0, 4.0, 8.0]   # rad/s of the roll command; 0: held at one end (the baseline)
  amplitude: 0.67      # rad: the command sweeps between -amplitude and +amplitude
  robots: 16           # per rate (at rate 0, half at each end)
  hold_s: 10.0         # s each rate is run
