# Regression (fuzz_path_loader): a 2-key loop of opposite views with uneven
# spacing. Squad's outer slerp is between antipodes at t = 4 exactly: the
# frame there came out turned 180 degrees about x, with a NaN angular speed.
camera-path: 1
fps: 30
loop: true
duration: 6
keys:
  - {t: 0, position: [4, 1, 0], look_at: [0, 1, 0]}
  - {t: 2, position: [-4, 1, 0], look_at: [0, 1, 0]}
