scene: 1
objects:
  - sphere: {radius: 1e999}
