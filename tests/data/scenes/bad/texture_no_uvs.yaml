scene: 1
objects:
  - mesh: meshes/texture_no_uvs.obj
