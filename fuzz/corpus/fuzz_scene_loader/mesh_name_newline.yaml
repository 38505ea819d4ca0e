scene: 1
objects:
  - mesh: "F


"
