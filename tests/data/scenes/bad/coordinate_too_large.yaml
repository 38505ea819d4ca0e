scene: 1
objects:
  - plane: {point: [0, 0, 0], size: 1e10}
