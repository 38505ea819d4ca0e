# hold.yaml — stop, look, move on.
#
# What it shows: two consecutive keys with the same position and the same
# view are a hold (docs/motion.md#holds): the camera is still between them, and the
# segments before and after arrive and leave at rest, with no swing past the
# held view (Godot's old Squad swung away and back between identical keys).
# Holds work with squad, bezier and c2-spline; position and orientation
# holds are independent (here keys 3 and 4 hold only the position while the
# camera pans). squad-uniform and lagrange are the lecture's formulas
# verbatim and know no holds.
#
# Try:  pathcast sample paths/hold.yaml --fps 4      (speed and angular_speed 0 from 2 s to 3.5 s)
#       pathcast sample paths/hold.yaml --fps 4 --orientation c2-spline
camera-path: 1
fps: 30
defaults: {fov_deg: 55}
interpolation:
  orientation: squad
  position: bezier
keys:
  - t: 0
    position: [-6, 1.6, 6]
    look_at: [0, 1, 0]
  - t: 2                                 # arrive ...
    position: [-2, 1.7, 3]
    look_at: [0, 1.2, 0]
  - t: 3.5                               # ... and hold the whole pose for 1.5 s
    position: [-2, 1.7, 3]
    look_at: [0, 1.2, 0]
  - t: 5                                 # move on to a spot, then pan there:
    position: [3, 2, 2]
    look_at: [0, 1, 0]
  - t: 6.5                               # same position, another view
    position: [3, 2, 2]
    look_at: [4, 1.5, -3]
