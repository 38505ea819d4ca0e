camera-path: 1
interpolation: {position: linear}
keys:
  - t: 0
    position: [0, 0, 0]
    look_at: [0, 0, -1]
    handles: {out: [0, 0, 0.5]}
  - t: 1
    position: [0, 0, 1]
    look_at: [0, 0, -1]
