# a scene with a sphere of negative radius (for bad/broken_scene.yaml)
scene: 1
objects:
  - sphere: {center: [0, 1, 0], radius: -1}
