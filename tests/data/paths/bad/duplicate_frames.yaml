camera-path: 1
fps: 24
keys:
  - frame: 0
    position: [0, 0, 0]
    look_at: [0, 0, -1]
  - t: 1
    position: [0, 0, 1]
    look_at: [0, 0, -1]
  - frame: 24
    position: [0, 0, 2]
    look_at: [0, 0, -1]
