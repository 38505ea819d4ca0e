# an output pattern with an unknown extension
batch: 1
jobs:
  - name: a
    scene: ../../../../scenes/primitives.yaml
    path: ../../render/short.yaml
    output: out/a_####.tif
