camera-path: 1
keys:
  - t: 0
    position: [1, 2, 3]
    look_at: [1, 2, 3]
  - t: 1
    position: [0, 0, 1]
    look_at: [0, 0, -1]
