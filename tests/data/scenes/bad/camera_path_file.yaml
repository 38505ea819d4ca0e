camera-path: 1
keys:
  - {t: 0, position: [0, 1, 5], look_at: [0, 1, 0]}
  - {t: 1, position: [1, 1, 5], look_at: [0, 1, 0]}
