# A short path for the render tests: 4 frames (t = 0, 0.1, 0.2, 0.3 at 10 fps)
# moving towards the origin, looking at a point 1 unit above it.
camera-path: 1
fps: 10
keys:
  - t: 0
    position: [1.5, 2.2, 6]
    look_at: [0, 1, 0]
  - t: 0.3
    position: [0.5, 2, 5]
    look_at: [0, 1, 0]
