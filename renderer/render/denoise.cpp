#include "render/denoise.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "base/error.h"

namespace pathcast::render {

namespace {

// The guide and work planes in Film::terms.work, one float per pixel
// each: structure of arrays, so a row of taps is a vectorisable loop.
enum Plane : int {
  kNx,
  kNy,
  kNz,      // 0 where invalid, so an invalid tap weighs nothing
  kDepth,   // 0 where invalid
  kValid,   // 1 where the pixel-centre ray hit and some sample saw the surface, else 0
  kPlaneA,  // n·right, n·up, n·forward: n·D for a camera direction D (camera.h)
  kPlaneB,
  kPlaneC,
  kPlaneD,        // z·(n·D) of the pixel's own point: n·(P − origin)
  kInvFootprint,  // 1 / (tolerance × pixel footprint at the pixel's depth)
  kAlbedoR,
  kAlbedoG,
  kAlbedoB,
  kSignal,  // 3 planes (R, G, B) × 2 (ping-pong)
  kPlanes = kSignal + 6
};

// Weights of the à-trous kernels: the 5-tap B3 spline of Dammertz et al.
// and its 3-tap counterpart (the linear B-spline), centred.
constexpr float kKernel5[5] = {1.0f / 16, 1.0f / 4, 3.0f / 8, 1.0f / 4, 1.0f / 16};
constexpr float kKernel3[3] = {1.0f / 4, 1.0f / 2, 1.0f / 4};

// Columns per block of one row: the accumulators live on the stack.
constexpr int kBlock = 256;

struct Planes {
  float* p[kPlanes];
  int width, height;
};

// One tap row of a pass: pixels [lo, hi) of row `row` against their taps
// `offset` pixels away, accumulated into acc (indexed from x0). A plain loop
// over restrict pointers with no branches, so it vectorises.
template <bool kAlbedo>
void accumulate_taps(const Planes& pl, std::size_t row, std::ptrdiff_t offset, int lo, int hi, int x0,
                     float k, float fx_step, float fx_first, float fy_q, float inv_step, float inv_albedo2,
                     int in, float* __restrict acc_r, float* __restrict acc_g, float* __restrict acc_b,
                     float* __restrict acc_w) {
  const float* __restrict nx = pl.p[kNx] + row;
  const float* __restrict ny = pl.p[kNy] + row;
  const float* __restrict nz = pl.p[kNz] + row;
  const float* __restrict pa = pl.p[kPlaneA] + row;
  const float* __restrict pb = pl.p[kPlaneB] + row;
  const float* __restrict pc = pl.p[kPlaneC] + row;
  const float* __restrict pd = pl.p[kPlaneD] + row;
  const float* __restrict foot = pl.p[kInvFootprint] + row;
  const float* __restrict ar = pl.p[kAlbedoR] + row;
  const float* __restrict ag = pl.p[kAlbedoG] + row;
  const float* __restrict ab = pl.p[kAlbedoB] + row;
  const float* __restrict z = pl.p[kDepth] + row;
  const float* __restrict sr = pl.p[kSignal + 3 * in + 0] + row;
  const float* __restrict sg = pl.p[kSignal + 3 * in + 1] + row;
  const float* __restrict sb = pl.p[kSignal + 3 * in + 2] + row;
  for (int x = lo; x < hi; ++x) {
    const std::ptrdiff_t q = x + offset;
    // Normal: max(0, n·n')^4 (an invalid tap has n = 0).
    float c = std::max(nx[x] * nx[q] + ny[x] * ny[q] + nz[x] * nz[q], 0.0f);
    c *= c, c *= c;
    // Plane: |n·(P_q − P_p)| = |z_q·(n·D_q) − z_p·(n·D_p)| in footprints × step.
    const float fx_q = static_cast<float>(x) * fx_step + fx_first;
    const float distance = std::abs(z[q] * (pa[x] * fx_q + pb[x] * fy_q + pc[x]) - pd[x]);
    const float plane = std::max(1.0f - distance * foot[x] * inv_step, 0.0f);
    float weight = k * c * plane;
    if constexpr (kAlbedo) {
      const float dr = ar[x] - ar[q], dg = ag[x] - ag[q], db = ab[x] - ab[q];
      weight *= std::max(1.0f - (dr * dr + dg * dg + db * db) * inv_albedo2, 0.0f);
    }
    const int i = x - x0;
    acc_r[i] += weight * sr[q], acc_g[i] += weight * sg[q], acc_b[i] += weight * sb[q];
    acc_w[i] += weight;
  }
}

// One à-trous pass at `step`: signal planes `in` → `out`, rows [y0, y1).
template <bool kAlbedo>
void filter_rows(const Planes& pl, const PinholeCamera::Basis& cam, const DenoiseParams& params, int step,
                 int in, int out, int y0, int y1) {
  const int w = pl.width, h = pl.height;
  const float inv_step = 1.0f / static_cast<float>(step);
  const float inv_albedo2 = 1.0f / (params.albedo_tolerance * params.albedo_tolerance);
  const float* sr = pl.p[kSignal + 3 * in + 0];
  const float* sg = pl.p[kSignal + 3 * in + 1];
  const float* sb = pl.p[kSignal + 3 * in + 2];
  float* dr = pl.p[kSignal + 3 * out + 0];
  float* dg = pl.p[kSignal + 3 * out + 1];
  float* db = pl.p[kSignal + 3 * out + 2];
  const float* valid = pl.p[kValid];
  const int radius = params.kernel_radius == 1 ? 1 : 2;
  const float* kernel = radius == 1 ? kKernel3 : kKernel5;
  alignas(64) float acc_r[kBlock], acc_g[kBlock], acc_b[kBlock], acc_w[kBlock];
  for (int y = y0; y < y1; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    for (int x0 = 0; x0 < w; x0 += kBlock) {
      const int x1 = std::min(x0 + kBlock, w);
      for (int i = 0; i < x1 - x0; ++i) acc_r[i] = acc_g[i] = acc_b[i] = acc_w[i] = 0.0f;
      for (int ty = 0; ty <= 2 * radius; ++ty) {
        const int qy = y + (ty - radius) * step;
        if (qy < 0 || qy >= h) continue;
        const float fy_q = 1.0f - (static_cast<float>(qy) + 0.5f) * cam.two_over_height;
        for (int tx = 0; tx <= 2 * radius; ++tx) {
          const int dx = (tx - radius) * step;
          // Columns whose tap lies inside the image.
          const int lo = std::max(x0, -dx), hi = std::min(x1, w - dx);
          if (lo >= hi) continue;
          const std::ptrdiff_t offset = static_cast<std::ptrdiff_t>(qy - y) * w + dx;
          // fx of the tap's column: ((x + dx) + 0.5)·2/W − 1.
          const float fx_first = (static_cast<float>(dx) + 0.5f) * cam.two_over_width - 1.0f;
          accumulate_taps<kAlbedo>(pl, row, offset, lo, hi, x0, kernel[ty] * kernel[tx], cam.two_over_width,
                                   fx_first, fy_q, inv_step, inv_albedo2, in, acc_r, acc_g, acc_b, acc_w);
        }
      }
      for (int x = x0; x < x1; ++x) {
        const std::size_t ip = row + static_cast<std::size_t>(x);
        const int i = x - x0;
        // A valid pixel's own tap has weight k > 0, so acc_w > 0 there.
        const bool v = valid[ip] != 0.0f;
        const float inv = 1.0f / (v ? acc_w[i] : 1.0f);
        dr[ip] = v ? acc_r[i] * inv : sr[ip];
        dg[ip] = v ? acc_g[i] * inv : sg[ip];
        db[ip] = v ? acc_b[i] * inv : sb[ip];
      }
    }
  }
}

// The pass compiled twice, as the tile kernel is (frame_renderer.cpp):
// `flatten` inlines the tap loop into each copy, vectorised 4 or 8 wide. The
// same IEEE operations per lane and no FMA, so both give the same bits.
using PassFunction = void (*)(const Planes&, const PinholeCamera::Basis&, const DenoiseParams&, bool, int,
                              int, int, int, int);

__attribute__((flatten)) void pass_baseline(const Planes& pl, const PinholeCamera::Basis& cam,
                                            const DenoiseParams& params, bool albedo, int step, int in,
                                            int out, int y0, int y1) {
  if (albedo)
    filter_rows<true>(pl, cam, params, step, in, out, y0, y1);
  else
    filter_rows<false>(pl, cam, params, step, in, out, y0, y1);
}
#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((flatten, target("avx2"))) void pass_avx2(const Planes& pl, const PinholeCamera::Basis& cam,
                                                        const DenoiseParams& params, bool albedo, int step,
                                                        int in, int out, int y0, int y1) {
  if (albedo)
    filter_rows<true>(pl, cam, params, step, in, out, y0, y1);
  else
    filter_rows<false>(pl, cam, params, step, in, out, y0, y1);
}
#endif

}  // namespace

void denoise_sky_term(Film& film, const PinholeCamera::Basis& cam, bool albedo_guide,
                      const DenoiseParams& params, bool avx2) {
  const std::size_t n = film.pixel_count();
  LightingTerms& t = film.terms;
  if (t.sky.size() != 3 * n || t.sky_albedo.size() != 3 * n)
    throw Error(ExitCode::Internal, "denoise_sky_term: the film has no sky term");
  if (n == 0 || params.passes <= 0) return;
  if (t.work.size() != kPlanes * n) t.work.assign(kPlanes * n, 0.0f);
  Planes pl;
  pl.width = film.width, pl.height = film.height;
  for (int k = 0; k < kPlanes; ++k) pl.p[k] = t.work.data() + static_cast<std::size_t>(k) * n;

  // Guides and the demodulated signal, from the Film.
  const float up_length = std::sqrt(cam.up[0] * cam.up[0] + cam.up[1] * cam.up[1] + cam.up[2] * cam.up[2]);
  const float footprint_scale = params.plane_tolerance * up_length * cam.two_over_height;
  const int w = film.width;
  tbb::parallel_for(0, film.height, [&](int y) {
    const float fy = 1.0f - (static_cast<float>(y) + 0.5f) * cam.two_over_height;
    for (int x = 0; x < w; ++x) {
      const std::size_t i = film.index(x, y);
      const float z = film.depth[i];
      const float* nrm = &film.normal[3 * i];
      const float* weight = &t.sky_albedo[3 * i];
      const bool valid = std::isfinite(z) && z > 0.0f && weight[0] + weight[1] + weight[2] > 0.0f;
      const float fx = (static_cast<float>(x) + 0.5f) * cam.two_over_width - 1.0f;
      float a = 0.0f, b = 0.0f, c = 0.0f;
      for (int k = 0; k < 3; ++k) {
        a += nrm[k] * cam.right[k];
        b += nrm[k] * cam.up[k];
        c += nrm[k] * cam.forward[k];
      }
      // An invalid pixel's zero normal gives it zero weight as anyone's tap.
      pl.p[kNx][i] = valid ? nrm[0] : 0.0f, pl.p[kNy][i] = valid ? nrm[1] : 0.0f;
      pl.p[kNz][i] = valid ? nrm[2] : 0.0f;
      pl.p[kDepth][i] = valid ? z : 0.0f;
      pl.p[kValid][i] = valid ? 1.0f : 0.0f;
      pl.p[kPlaneA][i] = a, pl.p[kPlaneB][i] = b, pl.p[kPlaneC][i] = c;
      pl.p[kPlaneD][i] = valid ? z * (a * fx + b * fy + c) : 0.0f;
      pl.p[kInvFootprint][i] = valid ? 1.0f / (footprint_scale * z) : 0.0f;
      pl.p[kAlbedoR][i] = film.albedo[3 * i], pl.p[kAlbedoG][i] = film.albedo[3 * i + 1];
      pl.p[kAlbedoB][i] = film.albedo[3 * i + 2];
      for (int k = 0; k < 3; ++k) {
        const float wk = weight[k];
        pl.p[kSignal + k][i] = valid && wk > 0.0f ? t.sky[3 * i + k] / wk : 0.0f;
      }
    }
  });

  PassFunction pass = &pass_baseline;
#if defined(__x86_64__) && defined(__GNUC__)
  if (avx2) pass = &pass_avx2;
#else
  (void)avx2;
#endif
  int in = 0;
  for (int level = 0; level < params.passes; ++level) {
    const int step = 1 << level;
    tbb::parallel_for(tbb::blocked_range<int>(0, film.height, 8), [&](const tbb::blocked_range<int>& r) {
      pass(pl, cam, params, albedo_guide, step, in, 1 - in, r.begin(), r.end());
    });
    in = 1 - in;
  }

  // Modulate back and replace the noisy sky term in the beauty.
  tbb::parallel_for(0, film.height, [&](int y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = film.index(x, y);
      if (pl.p[kValid][i] == 0.0f) continue;
      for (int k = 0; k < 3; ++k) {
        const float wk = t.sky_albedo[3 * i + k];
        if (!(wk > 0.0f)) continue;
        const float filtered = wk * pl.p[kSignal + 3 * in + k][i];
        film.rgba[4 * i + k] = film.rgba[4 * i + k] - t.sky[3 * i + k] + filtered;
      }
    }
  });
}

}  // namespace pathcast::render
