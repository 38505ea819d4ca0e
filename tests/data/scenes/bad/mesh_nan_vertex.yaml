scene: 1
objects:
  - mesh: meshes/nan_vertex.obj
