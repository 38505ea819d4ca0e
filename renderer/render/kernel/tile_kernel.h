// The tile loop body: 4×4-pixel blocks of a tile, staged and streamed to the
// Film (internal to render/, included by frame_renderer.cpp only).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#if defined(__x86_64__)
#include <immintrin.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "render/kernel/edge_rays.h"
#include "render/kernel/shading.h"

namespace pathcast::render::kernel {

// Copies n floats to the Film with streaming (non-temporal) stores: a
// frame's buffers (16 to 44 bytes a pixel) are far larger than the caches, and
// ordinary stores would first read every line back in. The widest aligned
// stores go in the middle; the ends are narrower.
struct StreamSse2 {
  static void copy(float* dst, const float* src, std::size_t n) {
#if defined(__SSE2__)
    std::size_t i = 0;
    for (; i < n && (reinterpret_cast<std::uintptr_t>(dst + i) & 15u) != 0; ++i) dst[i] = src[i];
    for (; i + 4 <= n; i += 4) _mm_stream_ps(dst + i, _mm_loadu_ps(src + i));
    for (; i < n; ++i) dst[i] = src[i];
#else
    std::memcpy(dst, src, n * sizeof(float));
#endif
  }
  static void fence() {
#if defined(__SSE2__)
    _mm_sfence();  // streaming stores are weakly ordered: publish them before the tile is reported done
#endif
  }
};

#if defined(__x86_64__) && defined(__GNUC__)
struct StreamAvx2 {
  __attribute__((target("avx2"))) static void copy(float* dst, const float* src, std::size_t n) {
    std::size_t i = 0;
    for (; i < n && (reinterpret_cast<std::uintptr_t>(dst + i) & 15u) != 0; ++i) dst[i] = src[i];
    for (; i + 4 <= n && (reinterpret_cast<std::uintptr_t>(dst + i) & 31u) != 0; i += 4)
      _mm_stream_ps(dst + i, _mm_loadu_ps(src + i));
    for (; i + 8 <= n; i += 8) _mm256_stream_ps(dst + i, _mm256_loadu_ps(src + i));
    for (; i + 4 <= n; i += 4) _mm_stream_ps(dst + i, _mm_loadu_ps(src + i));
    for (; i < n; ++i) dst[i] = src[i];
  }
  static void fence() { _mm_sfence(); }
};

struct StreamAvx512 {
  __attribute__((target("avx512f"))) static void copy(float* dst, const float* src, std::size_t n) {
    std::size_t i = 0;
    for (; i < n && (reinterpret_cast<std::uintptr_t>(dst + i) & 15u) != 0; ++i) dst[i] = src[i];
    for (; i + 4 <= n && (reinterpret_cast<std::uintptr_t>(dst + i) & 63u) != 0; i += 4)
      _mm_stream_ps(dst + i, _mm_loadu_ps(src + i));
    for (; i + 16 <= n; i += 16) _mm512_stream_ps(dst + i, _mm512_loadu_ps(src + i));
    for (; i + 4 <= n; i += 4) _mm_stream_ps(dst + i, _mm_loadu_ps(src + i));
    for (; i < n; ++i) dst[i] = src[i];
  }
  static void fence() { _mm_sfence(); }
};
#endif

// A tile's pixels are written here first, then copied to the Film row by row:
// a 4×4 block touches 16 rows of 4 Film buffers, which in a large image are
// all different cache lines; a staged row is one long sequential write.
constexpr int kStage = 32;  // pixels per side; a multiple of the 4-pixel block
struct Stage {
  alignas(64) float rgba[4 * kStage * kStage];
  alignas(64) float depth[kStage * kStage];
  alignas(64) float normal[3 * kStage * kStage];
  alignas(64) float albedo[3 * kStage * kStage];
  // The sky term and its albedo (FrameContext::keep_terms only).
  alignas(64) float sky[3 * kStage * kStage];
  alignas(64) float sky_albedo[3 * kStage * kStage];
};

// Block writes to the stage, at (sx, sy). A block always fits in the stage
// (sx, sy are multiples of 4 below kStage), so all 16 lanes are written, row
// by row with fixed-size loops the compiler turns into shuffles and vector
// stores; lanes outside the image are never copied out.
inline void write_aovs(const Surface& s, Stage& stage, int sx, int sy) {
  for (int r = 0; r < 4; ++r) {
    const int i = (sy + r) * kStage + sx;
    float* z = &stage.depth[i];
    float* n = &stage.normal[3 * i];
    float* a = &stage.albedo[3 * i];
    for (int col = 0; col < 4; ++col) {
      const int j = 4 * r + col;
      z[col] = s.depth[j];
      n[3 * col] = s.nx[j], n[3 * col + 1] = s.ny[j], n[3 * col + 2] = s.nz[j];
      a[3 * col] = s.ar[j], a[3 * col + 1] = s.ag[j], a[3 * col + 2] = s.ab[j];
    }
  }
}

inline void write_beauty(const Beauty& b, float scale, bool keep_terms, Stage& stage, int sx, int sy) {
  for (int r = 0; r < 4; ++r) {
    float* p = &stage.rgba[4 * ((sy + r) * kStage + sx)];
    for (int col = 0; col < 4; ++col) {
      const int j = 4 * r + col;
      p[4 * col] = b.r[j] * scale, p[4 * col + 1] = b.g[j] * scale;
      p[4 * col + 2] = b.b[j] * scale, p[4 * col + 3] = b.hits[j] * scale;
    }
  }
  if (!keep_terms) return;
  for (int r = 0; r < 4; ++r) {
    float* t = &stage.sky[3 * ((sy + r) * kStage + sx)];
    float* w = &stage.sky_albedo[3 * ((sy + r) * kStage + sx)];
    for (int col = 0; col < 4; ++col) {
      const int j = 4 * r + col;
      t[3 * col] = b.sky_r[j] * scale, t[3 * col + 1] = b.sky_g[j] * scale,
            t[3 * col + 2] = b.sky_b[j] * scale;
      w[3 * col] = b.weight_r[j] * scale, w[3 * col + 1] = b.weight_g[j] * scale,
            w[3 * col + 2] = b.weight_b[j] * scale;
    }
  }
}

// One 4×4 block whose top-left pixel is (bx, by), staged at (sx, sy); lanes
// outside [x_end, y_end) are inactive.
inline void render_block(const FrameContext& c, int bx, int by, int x_end, int y_end, Stage& stage, int sx,
                         int sy, TextureThread& thread) {
  static_assert(kStage % 4 == 0, "blocks must tile the stage");
  Mask inside;
  Points centre;
  if (bx + 4 <= x_end && by + 4 <= y_end) {
    for (int j = 0; j < kLanes; ++j) inside.lane[j] = -1;
  } else {  // a block at the tile's right or bottom edge
    for (int j = 0; j < kLanes; ++j)
      inside.lane[j] = (lane_x(bx, j) < x_end) & (lane_y(by, j) < y_end) ? -1 : 0;
  }
  for (int j = 0; j < kLanes; ++j) {
    centre.sx[j] = static_cast<float>(lane_x(bx, j)) + 0.5f;
    centre.sy[j] = static_cast<float>(lane_y(by, j)) + 0.5f;
  }
  const bool origins = casts_secondary_rays(c.integrator);
  const bool moving = c.shutter_bins > 0;  // motion blur: every beauty sample has its own camera
  Surface surface;
  Beauty beauty{};  // shade_sample sets every lane, but GCC cannot see it through the integrator switch
  // The pixel-centre ray gives Z, N and albedo (docs/aovs.md); with spp = 1
  // it is also the one beauty sample (unless under motion blur), otherwise
  // it is cast in addition — only when the film holds an AOV.
  const bool centre_is_beauty = c.spp == 1 && !moving;
  if (centre_is_beauty || c.film->held.any()) {
    packet::trace_primary(c.scene, c.camera, c.albedo, c.extent, inside, centre, origins && centre_is_beauty,
                          surface, thread);
    write_aovs(surface, stage, sx, sy);
  }
  // Samples on another surface than the centre's (kernel/edge_rays.h): the
  // centre ray has been cast, so its surface is known.
  const bool edges =
      c.keep_terms && c.edge_ao > 0 && c.ao_samples > 0 && !centre_is_beauty && c.film->held.any();
  const CentreSurface centre_surface(surface);
  EdgeRays edge_rays(c, bx, by);
  if (centre_is_beauty) {
    shade_sample(c, surface, bx, by, 0, beauty);
  } else {
    alignas(64) std::uint32_t seed_x[kLanes], seed_y[kLanes];
    for (int j = 0; j < kLanes; ++j) {
      seed_x[j] = pixel_seed(lane_x(bx, j), lane_y(by, j), kPixelX);
      seed_y[j] = pixel_seed(lane_x(bx, j), lane_y(by, j), kPixelY);
    }
    for (int sample = 0; sample < c.spp; ++sample) {
      // Sample `sample` of the pixel's Owen-scrambled (0,2)-sequence (the
      // pixel centre when spp = 1, as without blur).
      const std::uint32_t ux = van_der_corput(static_cast<std::uint32_t>(sample));
      const std::uint32_t uy = sobol2(static_cast<std::uint32_t>(sample));
      Points points = centre;
      if (c.spp > 1)
        for (int j = 0; j < kLanes; ++j) {
          points.sx[j] = static_cast<float>(lane_x(bx, j)) + unit_float(owen_scramble(ux, seed_x[j]));
          points.sy[j] = static_cast<float>(lane_y(by, j)) + unit_float(owen_scramble(uy, seed_y[j]));
        }
      if (moving) {
        // The sample's time: a hash of (frame, pixel, sample) picks one of
        // the shutter's cameras (docs/motion.md#interpolation: its own time, its own pose). The
        // frame stays in this hash: under blur the camera moves anyway.
        const PinholeCamera::Basis* lane_camera[kLanes];
        for (int j = 0; j < kLanes; ++j) {
          const std::uint64_t u = random_bits(c.frame, lane_x(bx, j), lane_y(by, j), sample, kShutter);
          lane_camera[j] = &c.shutter_cameras[(u * static_cast<std::uint64_t>(c.shutter_bins)) >> 32];
        }
        packet::trace_primary_with(
            c.scene, [&lane_camera](int j) -> const PinholeCamera::Basis& { return *lane_camera[j]; },
            c.albedo, c.extent, inside, points, origins, surface, thread);
      } else {
        packet::trace_primary(c.scene, c.camera, c.albedo, c.extent, inside, points, origins, surface,
                              thread);
      }
      if (sample == 0) {
        shade_sample(c, surface, bx, by, sample, beauty);
        if (edges) edge_rays.take(surface, centre_surface.other(surface), sample, beauty);
      } else {
        Beauty more;
        shade_sample(c, surface, bx, by, sample, more);
        if (edges) edge_rays.take(surface, centre_surface.other(surface), sample, more);
        accumulate(beauty, more);
      }
    }
    if (edges) edge_rays.finish(beauty);
  }
  write_beauty(beauty, 1.0f / static_cast<float>(c.spp), c.keep_terms, stage, sx, sy);
}

// Renders the pixels [x0, x1) × [y0, y1) of a tile, at most kStage on a side,
// whose blocks start at (x0, y0); blocks are clipped to the tile's end (tx1, ty1).
template <typename Stream>
inline void render_part(const FrameContext& c, int x0, int y0, int x1, int y1, int tx1, int ty1) {
  Stage stage;
  TextureThread thread;  // OIIO's per-thread state, once per part (on its first textured hit)
  for (int by = y0; by < y1; by += 4)
    for (int bx = x0; bx < x1; bx += 4) render_block(c, bx, by, tx1, ty1, stage, bx - x0, by - y0, thread);
  Film& film = *c.film;
  const scene::AovSet held = film.held;  // only the buffers something reads are stored
  const auto w = static_cast<std::size_t>(x1 - x0);
  for (int y = y0; y < y1; ++y) {
    const std::size_t i = film.index(x0, y), s = static_cast<std::size_t>(y - y0) * kStage;
    Stream::copy(&film.rgba[4 * i], &stage.rgba[4 * s], 4 * w);
    if (held.z) Stream::copy(&film.depth[i], &stage.depth[s], w);
    if (held.normal) Stream::copy(&film.normal[3 * i], &stage.normal[3 * s], 3 * w);
    if (held.albedo) Stream::copy(&film.albedo[3 * i], &stage.albedo[3 * s], 3 * w);
    if (c.keep_terms) {
      Stream::copy(&film.terms.sky[3 * i], &stage.sky[3 * s], 3 * w);
      Stream::copy(&film.terms.sky_albedo[3 * i], &stage.sky_albedo[3 * s], 3 * w);
    }
  }
  Stream::fence();
}

}  // namespace pathcast::render::kernel
