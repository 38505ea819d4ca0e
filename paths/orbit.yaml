# orbit.yaml — the simplest useful path: one full turn (360°) around the
# origin in 8 seconds, always looking at a point 1 unit above the origin.
#
# What it shows:
#   - the file's skeleton: `camera-path: 1`, fps, interpolation, keys;
#   - `look_at` orientation: the camera turns to face the target by itself;
#   - five keys 90° apart are enough: Bézier (position) and Squad (orientation)
#     round the square of keys into a smooth circle-like orbit.
#
# Try:  pathcast sample paths/orbit.yaml --fps 4
camera-path: 1
fps: 30
defaults: {fov_deg: 50}
interpolation:
  orientation: squad
  position: bezier
keys:
  - t: 0
    position: [0, 2, 6]
    look_at: [0, 1, 0]
  - t: 2
    position: [6, 2, 0]
    look_at: [0, 1, 0]
  - t: 4
    position: [0, 2, -6]
    look_at: [0, 1, 0]
  - t: 6
    position: [-6, 2, 0]
    look_at: [0, 1, 0]
  - t: 8
    position: [0, 2, 6]     # back where it started: a full turn
    look_at: [0, 1, 0]
