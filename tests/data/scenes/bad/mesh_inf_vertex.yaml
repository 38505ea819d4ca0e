scene: 1
objects:
  - mesh: meshes/inf_vertex.off
