scene: 1
objects:
  # crashed assimp 5.2 (SIGSEGV): 1000 vertices promised, 3 given
  - mesh: meshes/truncated_binary.ply
