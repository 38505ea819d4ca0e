camera-path: 1
keys:
  - t: 0
    position: [0, 0, 0]
    quat_xyzw: [1e-7, 0, 0, 1e-7]
  - t: 1
    position: [0, 0, 1]
    look_at: [0, 0, -1]
