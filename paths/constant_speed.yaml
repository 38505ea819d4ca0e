# constant_speed.yaml — uneven legs flown at one speed.
#
# What it shows: the keys are 2 s apart, but the legs between them are 2, 9
# and 3 units long. With `timing: keys` the camera crawls through the short
# legs and rushes through the long one (speed from ~1 to ~5 units/s); with
# `timing: constant-speed` every stretch between holds is re-timed by arc
# length so the camera moves at its average speed throughout, and the
# orientation follows the same re-timed parameter: every key's view is still
# reached, in order, just not at its keyed time. The total duration (6 s) is
# unchanged.
#
# Try:  pathcast sample paths/constant_speed.yaml --fps 4
#       pathcast metrics paths/constant_speed.yaml       (peak_speed ≈ length/6)
camera-path: 1
fps: 30
defaults: {fov_deg: 55}
interpolation:
  orientation: squad
  position: bezier
  timing: constant-speed
keys:
  - t: 0
    position: [-6, 1.6, 6]
    look_at: [0, 1, 0]
  - t: 2
    position: [-5, 1.8, 4.3]
    look_at: [0, 1.2, 0]
  - t: 4
    position: [3.5, 2.2, 1.5]
    look_at: [0, 1, 0]
  - t: 6
    position: [5, 1.6, -1]
    look_at: [-1, 1, -3]
