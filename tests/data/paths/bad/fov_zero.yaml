camera-path: 1
keys:
  - t: 0
    position: [0, 0, 0]
    look_at: [0, 0, -1]
    fov_deg: 0
  - t: 1
    position: [0, 0, 1]
    look_at: [0, 0, -1]
