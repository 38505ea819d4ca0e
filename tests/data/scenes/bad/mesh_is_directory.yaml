scene: 1
objects:
  - mesh: meshes/folder.obj
