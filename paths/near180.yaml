# near180.yaml — a 179° turn on the spot between two keys, then a walk.
#
# What it shows:
#   - quaternion interpolation takes the shorter way round: 179° turns left
#     (yaw +179°); a turn of 181° would go right instead, by −179°. At exactly
#     180° both ways are equally short and the direction would be arbitrary,
#     so keep such turns below 180° or add a key in the middle;
#   - keys are sign-canonicalised on load, so no segment flips the long way;
#   - holds: the first two keys have the same position, so the camera stands
#     still while it turns and then sets off from rest; the last two keys have
#     the same orientation, so the turn comes to rest at t = 2 instead of
#     swinging on past 179° and back (remove the hold by giving the last key
#     a slightly different yaw and sample again to see that swing).
#
# Try:  pathcast sample paths/near180.yaml --fps 4 --orientation slerp
#       pathcast sample paths/near180.yaml --fps 4 --orientation squad
camera-path: 1
fps: 30
interpolation:
  orientation: squad
  position: bezier
keys:
  - t: 0
    position: [0, 1.6, 4]
    euler_deg: {yaw: 0, pitch: 0, roll: 0}      # looking down −Z, toward the origin
  - t: 2
    position: [0, 1.6, 4]                        # same place: turn on the spot
    euler_deg: {yaw: 179, pitch: 0, roll: 0}    # almost all the way round: looking +Z
  - t: 5
    position: [0, 1.6, 8]
    euler_deg: {yaw: 179, pitch: 0, roll: 0}    # walk away along +Z, still looking +Z
