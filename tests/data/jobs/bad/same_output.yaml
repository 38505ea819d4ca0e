# two jobs writing the same files
batch: 1
jobs:
  - {name: a, scene: ../../../../scenes/primitives.yaml, path: ../../render/short.yaml, output: out/f_####.png}
  - {name: b, scene: ../../../../scenes/primitives.yaml, path: ../../render/short.yaml, output: ./out/f_####.png, integrator: normals}
