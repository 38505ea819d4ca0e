scene: 1
objects:
  - mesh: meshes/lines.obj
