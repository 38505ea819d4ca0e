# one sphere on a plane: a second small scene for the batch tests
scene: 1
objects:
  - plane: {point: [0, 0, 0], normal: [0, 1, 0], size: 50}
  - sphere: {center: [0, 1, 0], radius: 1}
    color: [0.2, 0.6, 0.9]
