scene: 1
objects:
  - mesh: meshes/texture_garbage.obj
