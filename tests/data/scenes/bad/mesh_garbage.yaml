scene: 1
objects:
  - box: {min: [-1, 0, -1], max: [1, 1, 1]}
  - mesh: meshes/garbage.ply
