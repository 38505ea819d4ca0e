# the scene file does not exist
batch: 1
jobs:
  - name: a
    scene: no_such_scene.yaml
    path: ../../render/short.yaml
    output: out/a_####.png
