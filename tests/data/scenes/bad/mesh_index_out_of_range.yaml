scene: 1
objects:
  - mesh: meshes/index_out_of_range.ply
    name: bad indices
