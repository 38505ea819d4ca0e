camera-path: 1
ease: {in: 0.5, out: 0.5}
keys:
  - t: 0
    position: [0, 0, 0]
    look_at: [0, 0, -1]
  - t: 1
    position: [0, 0, 1]
    look_at: [0, 0, -1]
