scene: 1
objects:
  - mesh: meshes/empty.obj
