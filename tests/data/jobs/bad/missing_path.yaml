# the second job's camera path does not exist
batch: 1
jobs:
  - {name: a, scene: ../../../../scenes/primitives.yaml, path: ../../render/short.yaml, output: out/a_####.png}
  - name: b
    scene: ../../../../scenes/primitives.yaml
    path: paths/missing.yaml
    output: out/b_####.png
