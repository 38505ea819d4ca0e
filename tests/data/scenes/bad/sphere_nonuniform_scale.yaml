scene: 1
objects:
  - sphere: {radius: 1}
    transform: {scale: [1, 2, 1]}
