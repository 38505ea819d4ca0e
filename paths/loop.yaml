# loop.yaml — a closed circuit around an atrium that repeats seamlessly.
#
# What it shows:
#   - `loop: true` with `duration`: key 0 recurs at t = duration (12 s), so
#     the last segment runs from the key at 9 s back to the first key;
#   - a loop has no ends: every key, key 0 included, gets a smooth tangent,
#     so frame 0 follows the last frame without a bump (the seam frame at
#     12 s itself is not rendered twice);
#   - the camera rises and dips (y between 1.4 and 2.6) while circling;
#   - `lagrange` cannot close a loop; use bezier (or linear).
#
# Try:  pathcast sample paths/loop.yaml --fps 2
camera-path: 1
fps: 30
loop: true
duration: 12
defaults: {fov_deg: 55}
interpolation:
  orientation: squad
  position: bezier
keys:
  - t: 0
    position: [7, 1.4, 0]
    look_at: [0, 1, 0]
  - t: 3
    position: [0, 2.6, -7]
    look_at: [0, 1, 0]
  - t: 6
    position: [-7, 1.4, 0]
    look_at: [0, 1, 0]
  - t: 9
    position: [0, 2.6, 7]
    look_at: [0, 1, 0]
