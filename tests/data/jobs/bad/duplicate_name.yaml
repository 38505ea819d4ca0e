# two jobs of one name
batch: 1
jobs:
  - {name: orbit, scene: ../../../../scenes/primitives.yaml, path: ../../render/short.yaml, output: out/a_####.png}
  - {name: orbit, scene: ../../../../scenes/primitives.yaml, path: ../../render/short.yaml, output: out/b_####.png}
