# ease.yaml — constant speed with gentle starts and stops, and a pause.
#
# What it shows:
#   - `ease: {in: 1, out: 0.8}` (path level, constant-speed timing only):
#     after every stop the speed ramps up over 1 s and before every stop it
#     ramps down over 0.8 s (a smootherstep speed profile, so velocity and
#     acceleration stay continuous); in between it is constant;
#   - a stop in the middle: keys 2 and 3 have the same position and view, a
#     hold — the camera stands still from 3 s to 4 s, arriving and leaving at
#     rest. Each stretch (0–3 s, 4–7 s) keeps its keyed duration and gets its
#     own speed.
#   - without `ease` the speed would jump from 0 to full at each stop.
#
# Try:  pathcast sample paths/ease.yaml --fps 10
camera-path: 1
fps: 30
defaults: {fov_deg: 55}
interpolation:
  orientation: squad
  position: bezier
  timing: constant-speed
ease: {in: 1, out: 0.8}
keys:
  - t: 0
    position: [-6, 1.6, 6]
    look_at: [0, 1, 0]
  - t: 1.5
    position: [-2, 1.7, 4]
    look_at: [0, 1, 0]
  - t: 3                                 # stop here ...
    position: [2, 1.8, 4]
    look_at: [0, 1, 0]
  - t: 4                                 # ... until 4 s (same pose: a hold)
    position: [2, 1.8, 4]
    look_at: [0, 1, 0]
  - t: 7
    position: [6, 2.4, -2]
    look_at: [0, 1, 0]
