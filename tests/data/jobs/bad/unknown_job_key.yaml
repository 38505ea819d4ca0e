# a misspelt key in a job
batch: 1
jobs:
  - name: a
    sene: ../../../../scenes/primitives.yaml
    path: ../../render/short.yaml
    output: out/a_####.png
