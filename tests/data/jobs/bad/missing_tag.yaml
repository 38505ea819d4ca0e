# no 'batch: 1' at all
jobs:
  - {name: a, scene: ../../../../scenes/primitives.yaml, path: ../../render/short.yaml, output: out/a_####.png}
