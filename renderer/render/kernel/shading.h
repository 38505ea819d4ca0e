// Integrators of one beauty sample on a 16-lane packet (internal to render/,
// included by frame_renderer.cpp only; see frame_renderer.h for the contract).
#pragma once

#include <cstdint>

#include "render/film.h"
#include "render/kernel/packet.h"
#include "render/kernel/sampling.h"
#include "scene/scene.h"

namespace pathcast::render::kernel {

using packet::Directions;
using packet::kLanes;
using packet::Mask;
using packet::Points;
using packet::Surface;

// Random dimensions of a pixel (docs/quality.md#samples): 0/1 scramble the
// pixel-sample sequence, 2/3 the sky-occlusion directions (one sequence over
// all the pixel's occlusion rays, sample after sample), 4 picks the shutter
// time under motion blur.
enum Dimension : int { kPixelX = 0, kPixelY = 1, kSkyU = 2, kSkyV = 3, kShutter = 4 };

struct FrameContext {
  RTCScene scene;
  EmbreeScene::AlbedoTable albedo;
  Lighting light;
  PinholeCamera::Basis camera;
  scene::Integrator integrator;
  int spp;
  int ao_samples;
  int frame;
  bool keep_terms;  // also stage the sky-light term apart, for the denoiser
  float extent;
  float depth_scale;  // depth ramp: grey = 1 / (1 + Z·depth_scale)
  Film* film;
  // Motion blur (docs/motion.md#interpolation): the cameras at the centres of `shutter_bins`
  // equal parts of the open shutter; a beauty sample takes the one its
  // hash (dimension kShutter) picks. None (0): every sample sees `camera`.
  const PinholeCamera::Basis* shutter_cameras;
  int shutter_bins;
  // Extra sky rays of each sample that sees another surface than the pixel
  // centre (kernel/edge_rays.h); such samples stay out of the filtered term.
  int edge_ao = 0;
  bool irradiance_weight = false;  // the sky term's weight is albedo × unoccluded sky irradiance (sky.h)
};

// Beauty of a packet's pixels: one sample, or the sum of several. The sky
// term (sky light × albedo for shaded, visibility for ao) and the albedo it
// is a multiple of (1 for ao; 0 on a miss; for shaded × the unoccluded sky
// irradiance when FrameContext::irradiance_weight) are part of r, g, b and
// also kept apart: they are what the denoiser filters (render/denoise.h).
struct alignas(64) Beauty {
  float r[kLanes], g[kLanes], b[kLanes];
  float hits[kLanes];
  float sky_r[kLanes], sky_g[kLanes], sky_b[kLanes];
  float weight_r[kLanes], weight_g[kLanes], weight_b[kLanes];
};

// Pixel of lane j in a 4×4 block at (bx, by).
inline int lane_x(int bx, int j) { return bx + (j & 3); }
inline int lane_y(int by, int j) { return by + (j >> 2); }

inline bool casts_secondary_rays(scene::Integrator integrator) {
  return integrator == scene::Integrator::Shaded || integrator == scene::Integrator::Ao;
}

// Sun and sky light at the hit lanes, as factors of the albedo (shaded
// only): sun = sun·max(0, n·l)·V_sun and sky = (1/N)·Σ V_k·L_sky(ω_k); and
// sky_visible = the unoccluded fraction of the N cosine-weighted rays.
// Cosine-weighted sampling makes the plain mean of the visible sky radiance
// an estimate of (1/π)∫ L_sky·V·cos dω. The N rays of beauty sample
// `sample` are points sample·N … sample·N + N − 1 of the pixel's scrambled
// Sobol sequence, so all the pixel's occlusion rays together stratify its
// hemisphere.
inline void light_and_occlusion(const FrameContext& c, const Surface& s, int bx, int by, int sample,
                                float lr[kLanes], float lg[kLanes], float lb[kLanes], float sky_r[kLanes],
                                float sky_g[kLanes], float sky_b[kLanes], float sky_visible[kLanes]) {
  for (int j = 0; j < kLanes; ++j) lr[j] = lg[j] = lb[j] = sky_visible[j] = 0.0f;
  for (int j = 0; j < kLanes; ++j) sky_r[j] = sky_g[j] = sky_b[j] = 0.0f;
  const bool shaded = c.integrator == scene::Integrator::Shaded;
  if (shaded) {
    Mask lit;
    Directions to_sun;
    alignas(64) float cosine[kLanes];
    for (int j = 0; j < kLanes; ++j) {
      cosine[j] = s.nx[j] * c.light.to_sun.x + s.ny[j] * c.light.to_sun.y + s.nz[j] * c.light.to_sun.z;
      lit.lane[j] = (s.hit.lane[j] != 0) & (cosine[j] > 0.0f) ? -1 : 0;
      to_sun.x[j] = c.light.to_sun.x, to_sun.y[j] = c.light.to_sun.y, to_sun.z[j] = c.light.to_sun.z;
    }
    if (lit.any()) {
      alignas(64) float visible[kLanes];
      packet::trace_occlusion(c.scene, lit, s, to_sun, visible);
      for (int j = 0; j < kLanes; ++j) {
        const float e = visible[j] * cosine[j];
        lr[j] = c.light.sun_radiance.x * e, lg[j] = c.light.sun_radiance.y * e,
        lb[j] = c.light.sun_radiance.z * e;
      }
    }
  }
  if (c.ao_samples <= 0 || !s.hit.any()) return;
  alignas(64) std::uint32_t seed_u[kLanes], seed_v[kLanes];
  for (int j = 0; j < kLanes; ++j) {
    seed_u[j] = pixel_seed(lane_x(bx, j), lane_y(by, j), kSkyU);
    seed_v[j] = pixel_seed(lane_x(bx, j), lane_y(by, j), kSkyV);
  }
  const auto first = static_cast<std::uint32_t>(sample) * static_cast<std::uint32_t>(c.ao_samples);
  for (int k = 0; k < c.ao_samples; ++k) {
    const std::uint32_t bu = van_der_corput(first + static_cast<std::uint32_t>(k));
    const std::uint32_t bv = sobol2(first + static_cast<std::uint32_t>(k));
    Directions dir;
    for (int j = 0; j < kLanes; ++j) {
      const float n[3] = {s.nx[j], s.ny[j], s.nz[j]};
      float d[3];
      cosine_direction(n, unit_float(owen_scramble(bu, seed_u[j])), unit_float(owen_scramble(bv, seed_v[j])),
                       d);
      dir.x[j] = d[0], dir.y[j] = d[1], dir.z[j] = d[2];
    }
    alignas(64) float visible[kLanes];
    packet::trace_occlusion(c.scene, s.hit, s, dir, visible);
    for (int j = 0; j < kLanes; ++j) {
      float r, g, b;
      sky_radiance(c.light, dir.y[j], r, g, b);
      sky_r[j] += visible[j] * r, sky_g[j] += visible[j] * g, sky_b[j] += visible[j] * b;
      sky_visible[j] += visible[j];
    }
  }
  const float inv = 1.0f / static_cast<float>(c.ao_samples);
  for (int j = 0; j < kLanes; ++j) {
    sky_visible[j] *= inv;
    sky_r[j] *= inv, sky_g[j] *= inv, sky_b[j] *= inv;
  }
}

// One beauty sample of every lane: the integrator's value where the ray hit,
// the sky where it missed.
inline void shade_sample(const FrameContext& c, const Surface& s, int bx, int by, int sample, Beauty& out) {
  alignas(64) float r[kLanes], g[kLanes], b[kLanes];
  for (int j = 0; j < kLanes; ++j) out.sky_r[j] = out.sky_g[j] = out.sky_b[j] = 0.0f;
  for (int j = 0; j < kLanes; ++j) out.weight_r[j] = out.weight_g[j] = out.weight_b[j] = 0.0f;
  switch (c.integrator) {
    case scene::Integrator::Shaded:
    case scene::Integrator::Ao: {
      alignas(64) float lr[kLanes], lg[kLanes], lb[kLanes], sr[kLanes], sg[kLanes], sb[kLanes],
          sky_visible[kLanes];
      light_and_occlusion(c, s, bx, by, sample, lr, lg, lb, sr, sg, sb, sky_visible);
      if (c.integrator == scene::Integrator::Shaded) {
        for (int j = 0; j < kLanes; ++j) {
          r[j] = s.ar[j] * (lr[j] + sr[j]), g[j] = s.ag[j] * (lg[j] + sg[j]),
          b[j] = s.ab[j] * (lb[j] + sb[j]);
          out.sky_r[j] = s.ar[j] * sr[j], out.sky_g[j] = s.ag[j] * sg[j], out.sky_b[j] = s.ab[j] * sb[j];
          out.weight_r[j] = s.ar[j], out.weight_g[j] = s.ag[j], out.weight_b[j] = s.ab[j];
        }
        if (c.irradiance_weight)
          for (int j = 0; j < kLanes; ++j) {
            float er, eg, eb;
            sky_irradiance(c.light, s.ny[j], er, eg, eb);
            out.weight_r[j] *= er, out.weight_g[j] *= eg, out.weight_b[j] *= eb;
          }
      } else {
        const float open = c.ao_samples > 0 ? 0.0f : 1.0f;  // no rays: nothing is known to occlude
        for (int j = 0; j < kLanes; ++j) {
          const float v = sky_visible[j] + open;
          const float on = s.hit.lane[j] ? 1.0f : 0.0f;
          r[j] = v, g[j] = v, b[j] = v;
          out.sky_r[j] = out.sky_g[j] = out.sky_b[j] = v * on;
          out.weight_r[j] = out.weight_g[j] = out.weight_b[j] = on;
        }
      }
      break;
    }
    case scene::Integrator::Normals:
      for (int j = 0; j < kLanes; ++j)
        r[j] = 0.5f * s.nx[j] + 0.5f, g[j] = 0.5f * s.ny[j] + 0.5f, b[j] = 0.5f * s.nz[j] + 0.5f;
      break;
    case scene::Integrator::Depth:
      // A grey ramp: 1 at the camera, 1/2 at a tenth of the scene's size.
      for (int j = 0; j < kLanes; ++j) {
        const float v = 1.0f / (1.0f + s.depth[j] * c.depth_scale);
        r[j] = v, g[j] = v, b[j] = v;
      }
      break;
    case scene::Integrator::Albedo:
    default:
      for (int j = 0; j < kLanes; ++j) r[j] = s.ar[j], g[j] = s.ag[j], b[j] = s.ab[j];
      break;
  }
  int all_hit = -1;
  for (int j = 0; j < kLanes; ++j) all_hit &= s.hit.lane[j];
  if (!all_hit) {  // some lane sees the sky
    for (int j = 0; j < kLanes; ++j) {
      float sr, sg, sb;
      sky_radiance(c.light, s.dir_y[j], sr, sg, sb);
      const bool hit = s.hit.lane[j] != 0;
      r[j] = hit ? r[j] : sr, g[j] = hit ? g[j] : sg, b[j] = hit ? b[j] : sb;
    }
  }
  for (int j = 0; j < kLanes; ++j) {
    out.r[j] = r[j], out.g[j] = g[j], out.b[j] = b[j];
    out.hits[j] = s.hit.lane[j] ? 1.0f : 0.0f;
  }
}

inline void accumulate(Beauty& sum, const Beauty& more) {
  for (int j = 0; j < kLanes; ++j) {
    sum.r[j] += more.r[j], sum.g[j] += more.g[j], sum.b[j] += more.b[j];
    sum.hits[j] += more.hits[j];
    sum.sky_r[j] += more.sky_r[j], sum.sky_g[j] += more.sky_g[j], sum.sky_b[j] += more.sky_b[j];
    sum.weight_r[j] += more.weight_r[j], sum.weight_g[j] += more.weight_g[j],
        sum.weight_b[j] += more.weight_b[j];
  }
}

}  // namespace pathcast::render::kernel
