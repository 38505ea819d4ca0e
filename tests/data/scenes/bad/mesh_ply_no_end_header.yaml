scene: 1
objects:
  # hung assimp 5.2 for ever: the header never ends
  - mesh: meshes/no_end_header.ply
