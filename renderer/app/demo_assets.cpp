// The embedded demo scene and path: copies of scenes/atrium.yaml and
// paths/atrium.yaml (tests/cli/render_demo_test.cpp checks they are equal;
// when you edit one, paste it here).
#include "app/demo_assets.h"

namespace pathcast::app {

namespace {

constexpr std::string_view kScene = R"yaml(# atrium.yaml — the standard flythrough and benchmark scene: a procedural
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
)yaml";

constexpr std::string_view kPath = R"yaml(camera-path: 1
fps: 24
defaults: {fov_deg: 60}
interpolation:
  orientation: squad
  position: bezier
keys:
  - t: 0
    position: [0, 2.2, 17]
    look_at: [0, 2.5, 0]
  - t: 2
    position: [0.5, 1.6, 6]
    look_at: [0, 1.8, -4]
  - t: 4
    position: [2, 4.2, -2]
    look_at: [5, 5.5, -6]
  - t: 6
    position: [0, 6.5, -7]
    look_at: [0, 8, 2]
  - t: 7.5
    position: [0, 5, -14]
    look_at: [0, 4, 0]
)yaml";

}  // namespace

std::string_view demo_scene_yaml() { return kScene; }
std::string_view demo_path_yaml() { return kPath; }

}  // namespace pathcast::app
