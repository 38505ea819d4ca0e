scene: 1
objects:
  - mesh: meshes/degenerate.obj
