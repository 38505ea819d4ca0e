# the scene file itself is wrong: reported in the scene file
batch: 1
jobs:
  - {name: a, scene: ../inputs/broken_scene.yaml, path: ../../render/short.yaml, output: out/a_####.png}
