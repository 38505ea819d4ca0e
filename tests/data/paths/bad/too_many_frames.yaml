camera-path: 1
fps: 1000000
keys:
  - t: 0
    position: [0, 0, 0]
    look_at: [0, 0, -1]
  - t: 100
    position: [0, 0, 1]
    look_at: [0, 0, -1]
