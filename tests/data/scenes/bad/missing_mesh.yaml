scene: 1
objects:
  - plane: {}
  - mesh: meshes/not_there.obj
    color: [0.8, 0.2, 0.2]
