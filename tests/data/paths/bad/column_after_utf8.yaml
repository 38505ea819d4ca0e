# Columns count characters, as editors do: "é" before the error is one
# column (yaml-cpp counts bytes; the column was one too far).
camera-path: 1
interpolation: {position: "bézier", orientation: sqaud}
keys:
  - {t: 0, position: [0, 0, 0], look_at: [0, 0, -1]}
  - {t: 1, position: [0, 0, 1], look_at: [0, 0, -1]}
