scene: 1
objects:
  - mesh: meshes/model.xyz
