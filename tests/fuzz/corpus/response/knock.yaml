format: hipan-response/1
source: hand-made
channels:
  vx:
    range: [-1, 1]
    accel: 4
    points:
      - {command: 0.5, delay: 0.02, tau: 0.1, gain: 0.8, noise: 0.1}
  vy:
    range: [-1, 1]
    accel: 4
    points:
      - {command: 0.5, delay: 0.02, tau: 0.1, gain: 0.8, noise: 0.1}
  wz:
    range: [-1, 1]
    accel: 4
    points:
      - {command: 0.5, delay: 0.02, tau: 0.1, gain: 0.8, noise: 0.1}
  h:
    range: [-1, 1]
    accel: 4
    points:
      - {command: 0.5, delay: 0.02, tau: 0.1, gain: 0.8, noise: 0.1}
  roll:
    range: [-1, 1]
    accel: 4
    points:
      - {command: 0.5, delay: 0.02, tau: 0.1, gain: 0.8, noise: 0.1}
posture:
  heights: [0.15, 0.3]
  rolls: [-0.5, 0.5]
  joint_deviation: [1, 2, 3, 4]
  fall_rate: [0, 0.1, 0, 0.2]
  height_reach: [0.15, 0.35]
  roll_reach: [-0.6, 0.6]
knock:
  speeds: [0, 0.15, 0.3, 0.5]
  heights: [0, 0.22, 0.27]
  fall_probability: [0, 0, 0.01, 0, 0.02, 0.01, 0.05, 0.02, 0.02, 0.1, 0.04, 0.03]
  collisions: [5, 40, 300, 8, 60, 400, 10, 50, 350, 4, 30, 200]
  window: 1
  source: test
