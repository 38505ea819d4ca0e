# frames beyond the path's 4 (0..3)
batch: 1
jobs:
  - name: a
    scene: ../../../../scenes/primitives.yaml
    path: ../../render/short.yaml
    output: out/a_####.png
    frames: 0-9
