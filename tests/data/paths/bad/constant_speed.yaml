camera-path: 1
interpolation:
  position: bezier
  timing: constant-speed
keys:
  - t: 0
    position: [0, 0, 0]
    look_at: [0, 0, -1]
  - t: 1
    position: [0, 0, 1]
    look_at: [0, 0, -1]
