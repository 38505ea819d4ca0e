scene: 1
objects:
  - generate: {atrium: {triangles: 5000000}}
