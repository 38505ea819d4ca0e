camera-path: 1
interpolation:
  position: lagrange
keys:
  - {t: 0, position: [0, 0, 0], look_at: [0, 0, -1]}
  - {t: 1, position: [1, 0, 0], look_at: [1, 0, -1]}
  - {t: 2, position: [2, 0, 0], look_at: [2, 0, -1]}
  - {t: 3, position: [3, 0, 0], look_at: [3, 0, -1]}
  - {t: 4, position: [4, 0, 0], look_at: [4, 0, -1]}
  - {t: 5, position: [5, 0, 0], look_at: [5, 0, -1]}
  - {t: 6, position: [6, 0, 0], look_at: [6, 0, -1]}
  - {t: 7, position: [7, 0, 0], look_at: [7, 0, -1]}
  - {t: 8, position: [8, 0, 0], look_at: [8, 0, -1]}
  - {t: 9, position: [9, 0, 0], look_at: [9, 0, -1]}
