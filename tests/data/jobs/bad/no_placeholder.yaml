# four frames into one file name
batch: 1
jobs:
  - name: a
    scene: ../../../../scenes/primitives.yaml
    path: ../../render/short.yaml
    output: out/a.png
