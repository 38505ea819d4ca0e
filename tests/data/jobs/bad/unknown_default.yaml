# a misspelt render option in the defaults
batch: 1
defaults: {width: 48, hieght: 27}
jobs:
  - {name: a, scene: ../../../../scenes/primitives.yaml, path: ../../render/short.yaml, output: out/a_####.png}
