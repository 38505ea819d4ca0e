// What a pathcast_bench run measures (command line of bench_main.cpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pathcast::bench {

struct Resolution {
  int width, height;
};

struct Options {
  std::vector<std::int64_t> sizes{10'000, 100'000, 1'000'000, 2'000'000};  // atrium triangles
  std::vector<Resolution> resolutions{{640, 360}, {1280, 720}, {1920, 1080}};
  int repeat = 5;                   // interleaved rounds; figures are medians over them
  int frames = 8;                   // flythrough poses per round (rays, robust)
  int e2e_frames = 24;              // frames per end-to-end run
  std::int64_t e2e_size = 300'000;  // scenes/atrium.yaml's atrium
  std::vector<std::string> sections{"rays",   "robust", "alloc", "e2e",     "codecs",
                                    "memory", "fit",    "path",  "quality", "primary"};
  std::string out_dir = "pathcast_bench_out";  // end-to-end and codec files (removed afterwards)
  std::string self;                            // this executable, for the memory probe children
  bool wants(const std::string& s) const;
};

// Sections, each printing its table to stdout.
void run_rays(const Options& o);     // raw vs pathcast depth/albedo/shaded, sizes × resolutions, BVH build
void run_robust(const Options& o);   // RTC_SCENE_FLAG_NONE vs ROBUST on the raw loop
void run_alloc(const Options& o);    // heap allocations per rendered frame
void run_e2e(const Options& o);      // render-only vs EXR vs EXR+PNG, frames/s
void run_codecs(const Options& o);   // EXR compressions, PNG zlib levels: ms, bytes, lossless check
void run_memory(const Options& o);   // peak RSS vs mesh + BVH, one child process per size
void run_fit(const Options& o);      // wall(N frames) = build + N·frame, `pathcast render` subprocesses
void run_path(const Options& o);     // CameraPath::pose_at, poses/s on one core
void run_quality(const Options& o);  // error vs converged, frame time, held-camera flicker per setting
void run_primary(const Options& o);  // depth integrator end to end (none, EXR) vs the raw loop, 1M 720p
int memory_probe(std::int64_t triangles);                         // the child of run_memory
int export_ply(std::int64_t triangles, const std::string& file);  // for compare_tools.sh

}  // namespace pathcast::bench
