scene: 2
objects: []
