camera-path: 1
keys:
  - t: 0
    position: [0, 0, 0]
    look_at: [0, 0, -1]
  - t: 1
    position: [0, 0, 1]
    quat_wxyz: [0, 0, 0, 0]
