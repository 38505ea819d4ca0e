camera-path: 1
keys:
  - t: 0
    position: {x: 0, y: 0, z: 0}
    look_at: [0, 0, -1]
  - t: 1
    position: [0, 0, 1]
    look_at: [0, 0, -1]
