scene: 1
objects:
  - sphere: {radius: "2"}
