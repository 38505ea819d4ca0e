scene: 1
objects:
  - sphere: {radius: 1}
    name: café
