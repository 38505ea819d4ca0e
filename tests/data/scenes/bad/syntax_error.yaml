scene: 1
objects:
  - sphere: {radius: 1
  - box: {min: [0, 0, 0], max: [1, 1, 1]}
