# the defaults' frames do not fit the job's path
batch: 1
defaults: {frames: 2-7}
jobs:
  - {name: short, scene: ../../../../scenes/primitives.yaml, path: ../../render/short.yaml, output: out/a_####.png}
