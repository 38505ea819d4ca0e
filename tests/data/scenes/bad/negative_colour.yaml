scene: 1
objects:
  - sphere: {radius: 1}
    color: [0.5, -0.1, 0.5]
