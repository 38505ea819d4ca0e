# bunny.yaml — the Stanford bunny (from Debian's glmark2-data package, which
# the set-up installs) on a plane beside a sphere: a real scanned mesh of
# about 70 k triangles imported through assimp (docs/formats.md: OBJ, PLY, glTF/GLB,
# OFF, STL). The file spans [-1, 1] with its base at y = -0.99; the
# transform scales it by 1.2 and lifts it onto the plane at y = 0.
#
# Mesh paths are relative to this file unless absolute, like this one.
# Try:
#   pathcast info scenes/bunny.yaml
#   pathcast render scenes/bunny.yaml paths/orbit.yaml -o out/bunny/frame_####.png --width 640 --height 360
scene: 1
sky: {zenith: [0.25, 0.45, 0.85], horizon: [0.8, 0.83, 0.88], ground: [0.32, 0.32, 0.3]}
sun: {direction: [-0.6, -1, -0.5], color: [1, 0.95, 0.88], intensity: 1.0}
render: {width: 1280, height: 720, spp: 4, integrator: shaded, ao_samples: 2}
objects:
  - mesh: /usr/share/glmark2/models/bunny.obj
    transform: {translate: [0, 1.19, 0], scale: 1.2}
    color: [0.8, 0.72, 0.6]
    name: bunny
  - plane: {point: [0, 0, 0], normal: [0, 1, 0], size: 400}
    color: [0.42, 0.43, 0.42]
    name: floor
  - sphere: {center: [2.3, 0.6, -1.5], radius: 0.6}
    color: [0.25, 0.45, 0.8]
    name: sphere
