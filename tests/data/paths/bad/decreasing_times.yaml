camera-path: 1
keys:
  - t: 0
    position: [0, 0, 0]
    look_at: [0, 0, -1]
  - t: 2
    position: [0, 0, 1]
    look_at: [0, 0, -1]
  - t: 1.5
    position: [0, 0, 2]
    look_at: [0, 0, -1]
