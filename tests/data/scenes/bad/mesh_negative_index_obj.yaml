scene: 1
objects:
  - mesh: meshes/negative_index.obj
