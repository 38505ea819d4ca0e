camera-path: 1
fps: 24
defaults: {fov_deg: 60}
interpolation:
  orientation: squad
  position: bezier
keys:
  - t: 0
    position: [0, 2.2, 17]
    look_at: [0, 2.5, 0]
  - t: 2
    position: [0.5, 1.6, 6]
    look_at: [0, 1.8, -4]
  - t: 4
    position: [2, 4.2, -2]
    look_at: [5, 5.5, -6]
  - t: 6
    position: [0, 6.5, -7]
    look_at: [0, 8, 2]
  - t: 7.5
    position: [0, 5, -14]
    look_at: [0, 4, 0]
