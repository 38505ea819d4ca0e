scene: 1
objects:
  - sphere: {radius: 1}
    colour: [1, 0, 0]
