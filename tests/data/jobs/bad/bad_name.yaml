# a name that is not a file-name token
batch: 1
jobs:
  - name: ../escape
    scene: ../../../../scenes/primitives.yaml
    path: ../../render/short.yaml
    output: out/a_####.png
