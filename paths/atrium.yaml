# atrium.yaml — the demo flythrough of scenes/atrium.yaml (6 s at 24 fps,
# 145 frames): from the entrance down the nave at eye height, rising while
# the view turns left to the sunlit colonnade and its gallery, and ending
# high at the far end, looking back along the nave.
#
# What it shows: a continuous left turn of about 180° spread over five
# evenly spaced keys — Squad keeps the angular velocity continuous at every
# key, Bézier keeps the climb smooth. Compare with
#   pathcast sample paths/atrium.yaml --orientation slerp --fps 4
camera-path: 1
fps: 24
defaults: {fov_deg: 60}
interpolation:
  orientation: squad
  position: bezier
keys:
  - t: 0                                 # outside the entrance, facing the nave
    position: [0, 1.9, 15]
    look_at: [0, 2.4, 0]
  - t: 1.5                               # in, at eye height
    position: [0.5, 1.7, 6.5]
    look_at: [-0.5, 2.3, -4]
  - t: 3                                 # rising, turning to the left colonnade
    position: [1.2, 2.8, 0]
    look_at: [-3.5, 3.8, -6]
  - t: 4.5                               # at gallery height, facing the arcade
    position: [2.3, 4.6, -4.5]
    look_at: [-3.5, 5.6, 0.5]
  - t: 6                                 # high at the far end, looking back
    position: [0.5, 5.4, -8.6]
    look_at: [-0.5, 2.4, 5]
