# zero samples
batch: 1
defaults:
  spp: 0
jobs:
  - {name: a, scene: ../../../../scenes/primitives.yaml, path: ../../render/short.yaml, output: out/a_####.png}
