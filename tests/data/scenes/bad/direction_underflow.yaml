scene: 1
sun: {direction: [1e-200, -1e-200, 0]}
