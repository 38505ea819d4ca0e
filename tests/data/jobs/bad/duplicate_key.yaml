# a key given twice
batch: 1
jobs:
  - name: a
    scene: ../../../../scenes/primitives.yaml
    path: ../../render/short.yaml
    spp: 1
    output: out/a_####.png
    spp: 4
