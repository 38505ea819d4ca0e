scene: 1
sky: {ground: [0.3, 0.3, 0.3, 1]}
