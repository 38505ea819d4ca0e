scene: 1
objects:
  - mesh: meshes/one_point.obj
