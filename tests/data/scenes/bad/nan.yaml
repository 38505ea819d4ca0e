scene: 1
sky: {zenith: [0.3, .nan, 0.9]}
