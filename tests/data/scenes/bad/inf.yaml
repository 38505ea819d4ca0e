scene: 1
sun: {direction: [0, -1, 0], intensity: .inf}
