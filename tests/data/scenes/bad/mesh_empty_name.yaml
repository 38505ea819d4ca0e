scene: 1
objects:
  - mesh: ""
