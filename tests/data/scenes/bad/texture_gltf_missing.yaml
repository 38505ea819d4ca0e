scene: 1
objects:
  - mesh: meshes/texture_gltf_missing.gltf
