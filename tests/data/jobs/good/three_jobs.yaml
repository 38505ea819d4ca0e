# three jobs on one scene (built once), two of them with their own options
batch: 1
defaults: {width: 48, height: 27, spp: 1}
jobs:
  - {name: a, scene: ../../../../scenes/primitives.yaml, path: ../../render/short.yaml, output: out/a/f_####.png}
  - {name: b, scene: ../../../../scenes/primitives.yaml, path: ../../render/short.yaml, output: out/b/f_####.png, integrator: normals, frames: 1-2}
  - {name: c, scene: ./../../../../scenes/primitives.yaml, path: ../../render/short.yaml, output: out/c/f_####.exr, png: true, orientation: slerp}
