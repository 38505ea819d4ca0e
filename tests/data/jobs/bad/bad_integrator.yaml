# a misspelt integrator in a job
batch: 1
jobs:
  - {name: a, scene: ../../../../scenes/primitives.yaml, path: ../../render/short.yaml, output: out/a_####.png, integrator: normls}
