# loop_c2.yaml — a closed circuit that is C² everywhere, seam included.
#
# What it shows: `loop: true` with `orientation: c2-spline`. A loop has no
# ends: the spline's key rates are solved periodically (the closing segment
# from the key at 7 s back to key 0 at 10 s is one more segment), so angular
# velocity and acceleration are continuous through the seam too, and frame
# 0 follows the last frame with no bump. The keys are unevenly spaced and
# the camera banks (roll) into the turns. Squad on the same loop is C¹.
#
# Try:  pathcast metrics paths/loop_c2.yaml --orientation squad,c2-spline
camera-path: 1
fps: 30
loop: true
duration: 10
defaults: {fov_deg: 55}
interpolation:
  orientation: c2-spline
  position: bezier
keys:
  - t: 0
    position: [7, 1.4, 0]
    look_at: [0, 1, 0]
    roll_deg: -8
  - t: 2
    position: [0, 2.6, -6]
    look_at: [0, 1, 0]
  - t: 5
    position: [-7, 1.4, 0]
    look_at: [0, 1, 0]
    roll_deg: 8
  - t: 7
    position: [0, 2.2, 7]
    look_at: [0, 1, 0]
