scene: 1
objects:
  - color: [1, 1, 1]
    name: nothing
