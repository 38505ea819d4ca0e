scene: 1
objects:
  - mesh: meshes/negative_list_length.ply
