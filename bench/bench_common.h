// Shared pieces of pathcast_bench: the benchmark scene and flythrough,
// clocks, medians, process memory, table output.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "path/camera_path.h"
#include "scene/scene.h"

namespace pathcast::bench {

// scenes/atrium.yaml (the demo scene: atrium + ground plane, sun, sky) with
// the atrium's triangle budget set and the render settings given.
scene::SceneDescription atrium_scene(std::int64_t triangles, int width, int height,
                                     scene::Integrator integrator, int ao_samples = 4);
// paths/atrium.yaml (the demo flythrough, 145 frames at 24 fps).
path::CameraPath atrium_path();
// `count` frame numbers spread evenly over the flythrough.
std::vector<int> spread_frames(const path::CameraPath& path, int count);

using Clock = std::chrono::steady_clock;
inline double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double median(std::vector<double> values);

// Process memory from /proc/self/status, in bytes: VmHWM (peak resident) and VmRSS.
std::int64_t peak_resident_bytes();
std::int64_t resident_bytes();

double mib(std::int64_t bytes);

// "1.23 M" style numbers and a one-line machine description for the header.
std::string machine_summary();
std::string load_average();

}  // namespace pathcast::bench
