scene: 1
render: {width: 64, height: 36, spp: 0}
