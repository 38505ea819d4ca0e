# atrium.yaml — the standard flythrough and benchmark scene: a procedural
# colonnaded atrium (about 20×20 units centred on the origin, floor at y = 0,
# nave along z, open at both ends, barrel vault open along its crown), lit
# by a low sun through the skylight and a blue sky.
#
# `pathcast demo` renders this scene (it is compiled into the binary) with
# paths/atrium.yaml. The triangle budget scales the tessellation: try
# `pathcast info scenes/atrium.yaml`, then raise `triangles` (up to 2000000)
# for benchmarks.
scene: 1
sky: {zenith: [0.25, 0.45, 0.85], horizon: [0.8, 0.83, 0.88], ground: [0.3, 0.27, 0.24]}
sun: {direction: [-0.45, -1, -0.35], color: [1, 0.93, 0.82], intensity: 3}
render: {width: 1280, height: 720, spp: 1, integrator: shaded, ao_samples: 4}
objects:
  - generate: {atrium: {triangles: 300000, seed: 1}}
