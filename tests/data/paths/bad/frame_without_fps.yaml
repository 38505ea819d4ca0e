camera-path: 1
keys:
  - frame: 0
    position: [0, 0, 0]
    look_at: [0, 0, -1]
  - frame: 30
    position: [0, 0, 1]
    look_at: [0, 0, -1]
