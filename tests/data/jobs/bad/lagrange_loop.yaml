# lagrange cannot close a loop
batch: 1
jobs:
  - name: a
    scene: ../../../../scenes/primitives.yaml
    path: ../../../../paths/loop.yaml
    output: out/a_####.png
    position: lagrange
