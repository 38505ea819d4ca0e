# A loop: handles are allowed on every key, `in` on the first and `out` on the last included.
camera-path: 1
loop: true
duration: 4
keys:
  - t: 0
    position: [4, 1, 0]
    look_at: [0, 1, 0]
    handles: {in: [4, 1, 1], out: [4, 1, -1]}
  - t: 2
    position: [-4, 1, 0]
    look_at: [0, 1, 0]
    handles: {out: [-4, 1, 1]}
