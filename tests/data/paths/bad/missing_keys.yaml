camera-path: 1
fps: 30
