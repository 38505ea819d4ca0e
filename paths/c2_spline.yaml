# c2_spline.yaml — a turning flythrough without acceleration jumps.
#
# What it shows: `orientation: c2-spline`, an interpolating rotation spline
# whose angular velocity AND angular acceleration are continuous at every
# key. Squad keeps only the angular velocity continuous: its angular
# acceleration jumps at each key, which reads as a small "kick" in a fast
# turn. The keys are unevenly spaced (1, 2.5, 1 and 1.5 s).
#
# Try:  pathcast metrics paths/c2_spline.yaml --orientation squad,c2-spline
#       (max_alpha_jump: squad's is large, c2-spline's ≈ 0)
camera-path: 1
fps: 30
defaults: {fov_deg: 55}
interpolation:
  orientation: c2-spline
  position: bezier
keys:
  - t: 0
    position: [-7, 1.6, 7]
    look_at: [0, 1.5, 0]
  - t: 1
    position: [-4, 1.8, 3]
    look_at: [4, 2, -2]
  - t: 3.5
    position: [1, 2.4, 1]
    euler_deg: {yaw: 120, pitch: -10, roll: 5}
  - t: 4.5
    position: [4, 2, -2]
    look_at: [0, 1, 3]
  - t: 6
    position: [6, 1.6, -6]
    look_at: [0, 3, 0]
