scene: 1
objects:
  - sphere: {center: [0, 1, 0], radius: 1, radius: 2}
