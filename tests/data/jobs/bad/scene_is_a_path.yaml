# scene and path swapped
batch: 1
jobs:
  - {name: a, scene: ../../render/short.yaml, path: ../../../../scenes/primitives.yaml, output: out/a_####.png}
