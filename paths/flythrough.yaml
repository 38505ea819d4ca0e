# flythrough.yaml — a walk through an atrium (about 20×20 units, floor at
# y = 0), entering at one corner and ending near the opposite wall.
#
# What it shows:
#   - uneven key spacing (1.5 s, 3 s, 1 s, 2.5 s): the time-aware Squad and
#     Bézier keep the motion smooth in time, not just in shape;
#   - every orientation form: look_at (with up and roll_deg), euler_deg,
#     quat_wxyz and quat_xyzw;
#   - a key given by `frame:` instead of `t:` (needs the explicit fps);
#   - a field-of-view change (zooming in and out) and explicit Bézier handles.
#     Handles are absolute points. To keep the velocity continuous through a
#     key, put `in` and `out` on one line through it, at distances in the
#     ratio of the two segments' durations (here 3 s before, 1 s after, so
#     `out` is a third as far from the key as `in`).
#
# Try:  pathcast sample paths/flythrough.yaml --fps 2
#       pathcast sample paths/flythrough.yaml --orientation squad-uniform --fps 2
camera-path: 1
fps: 24
defaults: {fov_deg: 60}
interpolation:
  orientation: squad
  position: bezier
keys:
  - t: 0                                  # enter at a corner, wide angle
    position: [-8, 1.6, 8]
    look_at: [0, 1.5, 0]
  - t: 1.5                                # yaw −45°: facing +X −Z, along the diagonal
    position: [-4, 1.8, 4]
    euler_deg: {yaw: -45, pitch: -5, roll: 0}
  - frame: 108                            # = 4.5 s at 24 fps; rise to the balcony
    position: [2, 2.8, 0]
    quat_wxyz: [0.9659258, 0, 0.2588190, 0]   # yaw 30°: looking −Z, a little to the left
    fov_deg: 50
    handles: {in: [0.5, 2.8, 1.5], out: [2.5, 2.8, -0.5]}   # 1.5 and 0.5 along (1, 0, -1)
  - t: 5.5                                # a quick bank while zooming in on a detail
    position: [4, 1.2, -4]
    look_at: [1, 1, -8]
    up: [0, 1, 0]
    roll_deg: 10
    fov_deg: 35
  - t: 8                                  # settle at the far wall, zoomed out again
    position: [6, 2, -7]
    quat_xyzw: [0, 0.5, 0, 0.8660254]      # yaw 60°: looking toward −X −Z
    fov_deg: 55
