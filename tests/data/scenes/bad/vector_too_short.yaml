scene: 1
objects:
  - sphere: {center: [0, 1], radius: 1}
