# Every orientation form, frames and explicit methods.
camera-path: 1
fps: 24
defaults: {fov_deg: 40}
interpolation: {orientation: slerp, position: linear, timing: keys}
keys:
  - frame: 0
    position: [0, 0, 5]
    look_at: [0, 0, 0]
  - frame: 12
    position: [5, 0, 0]
    look_at: [0, 0, 0]
    up: [0, 2, 0]
    roll_deg: 30
  - t: 1.0
    position: [0, 0, -5]
    euler_deg: {yaw: 180, pitch: 0, roll: 0}
    fov_deg: 70
  - t: 1.5
    position: [-5, 0, 0]
    quat_wxyz: [2, 0, -2, 0]
  - t: 2
    position: [0, 1, 5]
    quat_xyzw: [0, 0, 0, -3]
