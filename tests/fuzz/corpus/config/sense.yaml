# what the robot senses. numbers from the paper name their place; the rest are
# our choices (docs/observations.md).
camera:
  width: 320            # px, SPEC §5: the depth image is 180 x 320
  height: 180
  hfov_deg: 87.0        # d435i depth field of view
  vfov_deg: 58.0
  position: [0.25, 0.0, 0.12]   # m in the body frame, paper §IV-D (zero tilt)
  pitch: 0.0
  clip: 4.0             # m, paper §IV-D: clip at 4 m, then normalise to [0, 1]
  near: 0.01
augment:                # training only, paper §IV-D: random erasing, gaussian blur, additive noise
  erase_prob: 0.5
  erase_max_count: 3
  erase_area: [0.01, 0.06]
  erase_aspect: [0.3, 3.3]
  erase_value: 0.0
  blur_prob: 0.3
  blur_sigma: [0.5, 1.5]
  noise_std: 0.01
  mount_offset: 0.05      # m, paper §IV-D: Δp ~ U(-0.05, 0.05)^3, per episode
  pitch_offset_deg: 2.5   # deg, paper §IV-D: Δθy ~ U(-2.5°, 2.5°), per episode
preprocess:             # the robot's realsense, paper §V-D: clipped, normalised and hole-filled
  depth_unit: 0.001     # m per 16-bit unit (mm)
  fill: nearest         # nearest | farthest | none
  max_fill_passes: 64
local_maps:             # paper §IV-B: M_3D 14x11x11 and M_2.5D 31x21 at 0.1 m; extents are ours
  map3d_x: {n: 14, start: -0.4, step: 0.1}
  map3d_y: {n: 11, start: -0.5, step: 0.1}
  map3d_z: {n: 11, start: 0.1, step: 0.1}   # above the ground: bumps below 0.1 m do not show
  map25d_x: {n: 31, start: -1.0, step: 0.1}
  map25d_y: {n: 21, start: -1.0, step: 0.1}
  elevation_clip: 1.0
  scan_x: {n: 17, start: -0.8, step: 0.1}   # legged_gym's measured_points_x
  scan_y: {n: 11, start: -0.5, step: 0.1}
