// The denoiser (docs/quality.md#denoiser): an edge-avoiding à-trous wavelet
// filter (Dammertz et al., "Edge-Avoiding À-Trous Wavelet Transform for fast
// Global Illumination Filtering", HPG 2010) over the noisy part of the
// beauty only — the sky light (shaded) or the visibility (ao) — divided by
// the albedo it multiplies and the unoccluded sky's irradiance at the
// sample's normal (render/sky.h), filtered, and multiplied back. Only the
// samples that hit the pixel centre's surface are in it; the others stay
// in the beauty with extra sky rays (render/kernel/edge_rays.h). The sun term is
// never filtered: its shadow edges are sharp lighting edges that no guide
// sees, and one shadow ray per sample has no noise to remove.
//
// Guides: the exact pixel-centre normal, depth and albedo of the Film. Two
// pixels are averaged only when they face the same way (weight
// max(0, n_p·n_q)^4), lie on the same
// plane (the distance of one from the other's tangent plane, measured in
// pixel footprints) and have the same albedo, so silhouettes, creases and
// albedo edges stay sharp.
//
// Deterministic: every output pixel is a fixed sequence of IEEE operations on
// the Film's values (no libm, no FMA, no reductions across threads), so the
// result is the same for any thread count or tile size. Nothing is allocated
// per pixel: the work planes live in Film::terms.
#pragma once

#include "render/camera.h"
#include "render/film.h"

namespace pathcast::render {

struct DenoiseParams {
  int passes = 3;         // à-trous levels; pass i reads taps 2^i pixels apart
  int kernel_radius = 1;  // 1: 3×3 taps per pass (linear B-spline), 2: 5×5 (B3 spline)
  float plane_tolerance =
      1.0f;  // plane distance, in pixel footprints × the pass's step, at which weight is 0
  float albedo_tolerance = 0.1f;  // albedo difference (RGB distance) at which weight is 0
  // Demodulate the sky light by the unoccluded sky's irradiance at each
  // sample's normal too (render/sky.h), so the filter sees the fraction of
  // the sky that is open rather than light that also changes with the normal.
  bool irradiance = true;
  // Extra sky rays of each sample that hit another surface than the pixel
  // centre; such samples stay out of the filtered term (render/kernel/edge_rays.h).
  int edge_ao = 8;
};

// Filters the sky term of `film` in place: film.rgba's RGB become
// rgb − sky + sky_albedo · filtered(sky / sky_albedo) where the pixel-centre
// ray hit; A, Z, N and albedo are not touched. film.terms.sky and
// .sky_albedo must be filled (render_frame does it when denoising);
// `camera` is the frame's (the plane test rebuilds positions from depth).
// `albedo_guide`: false for ao, whose value does not depend on albedo.
// `avx2`: use the AVX2 copy of the filter (the caller has checked the CPU);
// the result is the same bits either way.
void denoise_sky_term(Film& film, const PinholeCamera::Basis& camera, bool albedo_guide,
                      const DenoiseParams& params = {}, bool avx2 = false);

}  // namespace pathcast::render
