scene: 1
render: {spp: 2}
objects: []
render: {spp: 4}
