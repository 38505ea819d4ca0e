scene: 1
objects:
  # 1 mm wide, a million km from the origin: one point in single precision
  - plane: {point: [1e9, 0, 0], normal: [0, 1, 0], size: 0.001}
