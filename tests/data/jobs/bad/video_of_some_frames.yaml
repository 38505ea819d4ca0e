# a video needs every frame
batch: 1
jobs:
  - name: a
    scene: ../../../../scenes/primitives.yaml
    path: ../../render/short.yaml
    output: out/a_####.png
    frames: 0-1
    video: out/a.mp4
