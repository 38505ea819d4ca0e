// Film: the buffers of one rendered frame (docs/aovs.md). Row-major, pixel
// (0,0) top-left, linear values. Produced by render/, consumed by output/.
//
// The beauty is always held; of the AOV buffers only those in `held` are
// sized and filled, the others stay empty: a frame whose outputs write no
// normals costs no normal buffer, no streaming stores to it and no memory
// bandwidth. The caller decides what is held (render_frame's
// FrameOptions::store): what the outputs write, plus what any later pass
// reads.
#pragma once

#include <cstddef>
#include <vector>

#include "scene/scene.h"

namespace pathcast::render {

// Internal, never written: the beauty's sky-light term kept apart for the
// denoiser (docs/quality.md#denoiser), filled only when it runs. The sun
// term is not in it: its shadow edges are sharp and must not be filtered.
struct LightingTerms {
  // Both over the samples that hit the pixel centre's surface (the others
  // are left out: render/kernel/edge_rays.h), summed and divided by spp.
  std::vector<float> sky;         // 3 per pixel: albedo × sky light (ao: visibility)
  std::vector<float> sky_albedo;  // 3 per pixel: albedo × unoccluded sky irradiance (ao: coverage)
  std::vector<float> work;        // the denoiser's guide and work planes (render/denoise.cpp)
};

struct Film {
  int width = 0;
  int height = 0;
  scene::AovSet held = scene::AovSet::all();  // which of depth, normal, albedo are sized and filled
  std::vector<float> rgba;                    // 4 per pixel: beauty RGB (linear) + A = coverage
  std::vector<float> depth;                   // 1 per pixel: Z, positive along the view axis, +inf on a miss
  std::vector<float> normal;                  // 3 per pixel: world normal (0,0,0 on a miss)
  std::vector<float> albedo;                  // 3 per pixel: surface colour (0,0,0 on a miss)
  LightingTerms terms;                        // internal (see above); sized by the renderer when it denoises

  Film() = default;
  Film(int w, int h, scene::AovSet aovs = scene::AovSet::all()) { resize(w, h, aovs); }

  void resize(int w, int h, scene::AovSet aovs = scene::AovSet::all()) {
    width = w;
    height = h;
    held = aovs;
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    rgba.assign(4 * n, 0.0f);
    sized(depth, aovs.z ? n : 0);
    sized(normal, aovs.normal ? 3 * n : 0);
    sized(albedo, aovs.albedo ? 3 * n : 0);
  }
  bool matches(int w, int h, scene::AovSet aovs) const { return width == w && height == h && held == aovs; }
  std::size_t pixel_count() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  }
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
  }

 private:
  // An unused buffer gives its memory back (a recycled film may have held it).
  static void sized(std::vector<float>& v, std::size_t n) {
    if (n == 0)
      std::vector<float>().swap(v);
    else
      v.assign(n, 0.0f);
  }
};

}  // namespace pathcast::render
