camera-path: 1
fps: 30
keys:
  - frame: 0
    position: [0, 0, 0]
    look_at: [0, 0, -1]
  - frame: 1.5
    position: [0, 0, 1]
    look_at: [0, 0, -1]
