// Extra sky rays for the samples of a pixel that see another surface than
// its centre (internal to render/, included by tile_kernel.h only; see
// docs/quality.md#edges).
//
// The denoiser's guides are the pixel-centre normal, depth and albedo, so
// it can only filter the light of the centre's surface: a sample that hit
// another surface (across a silhouette, a crease, off the edge of a column)
// would drag that surface's light into the centre's neighbours and back.
// Such samples are kept out of the filtered term and get `edge_ao` more sky
// rays instead, so their unfiltered light is less noisy. They are queued per
// 4×4 block and traced 16 at a time: one sample at a silhouette has few such
// lanes, and a packet of mostly inactive lanes costs nearly a full one.
//
// Determinism: a queued sample's rays are points of its own pixel's
// sequence, after all the regular ones (regular + sample·edge_ao + k); its
// correction goes into a per-lane sum in sample order, whatever the queue's
// flushes, so the pixel does not depend on which other pixels share its
// block.
#pragma once

#include <cmath>
#include <cstdint>

#include "render/kernel/shading.h"

namespace pathcast::render::kernel {

// A sample sees another surface than the pixel centre when it hit and the
// centre did not, when its normal is more than acos(kEdgeCosine) ≈ 18° away,
// or when its depth differs by more than kEdgeDepth × the centre's.
constexpr float kEdgeCosine = 0.95f;
constexpr float kEdgeDepth = 0.05f;

// The pixel centre's surface of each lane, to compare the samples with.
struct alignas(64) CentreSurface {
  float nx[kLanes], ny[kLanes], nz[kLanes], depth[kLanes];
  int hit[kLanes];

  explicit CentreSurface(const Surface& s) {
    for (int j = 0; j < kLanes; ++j) {
      nx[j] = s.nx[j], ny[j] = s.ny[j], nz[j] = s.nz[j], depth[j] = s.depth[j];
      hit[j] = s.hit.lane[j];
    }
  }
  // The lanes of `s` (one sample) that hit another surface than the centre.
  Mask other(const Surface& s) const {
    Mask m;
    for (int j = 0; j < kLanes; ++j) {
      const float cosine = s.nx[j] * nx[j] + s.ny[j] * ny[j] + s.nz[j] * nz[j];
      const float dz = std::abs(s.depth[j] - depth[j]);
      const bool differs = (hit[j] == 0) | (cosine < kEdgeCosine) | (dz > kEdgeDepth * depth[j]);
      m.lane[j] = s.hit.lane[j] & (differs ? -1 : 0);
    }
    return m;
  }
};

class EdgeRays {
 public:
  EdgeRays(const FrameContext& c, int bx, int by) : c_(c) {
    for (int j = 0; j < kLanes; ++j) {
      seed_u_[j] = pixel_seed(lane_x(bx, j), lane_y(by, j), kSkyU);
      seed_v_[j] = pixel_seed(lane_x(bx, j), lane_y(by, j), kSkyV);
      sum_r_[j] = sum_g_[j] = sum_b_[j] = 0.0f;
    }
  }

  // Takes the `other` lanes of one sample out of its kept sky term (`b`
  // holds that sample alone) and queues them for more rays.
  void take(const Surface& s, const Mask& other, int sample, Beauty& b) {
    for (int j = 0; j < kLanes; ++j) {
      if (!other.lane[j]) continue;
      Entry& e = queue_[count_++];
      e.lane = j, e.sample = sample;
      e.ox = s.ox[j], e.oy = s.oy[j], e.oz = s.oz[j];
      e.nx = s.nx[j], e.ny = s.ny[j], e.nz = s.nz[j];
      const bool shaded = c_.integrator == scene::Integrator::Shaded;
      e.ar = shaded ? s.ar[j] : 1.0f, e.ag = shaded ? s.ag[j] : 1.0f, e.ab = shaded ? s.ab[j] : 1.0f;
      e.sky_r = b.sky_r[j], e.sky_g = b.sky_g[j], e.sky_b = b.sky_b[j];
      b.sky_r[j] = b.sky_g[j] = b.sky_b[j] = 0.0f;
      b.weight_r[j] = b.weight_g[j] = b.weight_b[j] = 0.0f;
    }
    while (count_ >= kLanes) flush(kLanes);
  }

  // Traces what is queued and adds every lane's corrections to `sum`.
  void finish(Beauty& sum) {
    if (count_ > 0) flush(count_);
    for (int j = 0; j < kLanes; ++j) sum.r[j] += sum_r_[j], sum.g[j] += sum_g_[j], sum.b[j] += sum_b_[j];
  }

 private:
  struct Entry {
    int lane, sample;
    float ox, oy, oz, nx, ny, nz, ar, ag, ab, sky_r, sky_g, sky_b;
  };

  // The first n queued samples: edge_ao rays each, then each sample's sky
  // light becomes the mean over its ao_samples + edge_ao rays.
  void flush(int n) {
    Surface s;
    Mask active;
    for (int i = 0; i < kLanes; ++i) {
      const Entry& e = queue_[i < n ? i : 0];
      active.lane[i] = i < n ? -1 : 0;
      s.ox[i] = e.ox, s.oy[i] = e.oy, s.oz[i] = e.oz;
    }
    alignas(64) float r[kLanes] = {}, g[kLanes] = {}, b[kLanes] = {};
    const auto regular = static_cast<std::uint32_t>(c_.spp) * static_cast<std::uint32_t>(c_.ao_samples);
    const bool shaded = c_.integrator == scene::Integrator::Shaded;
    for (int k = 0; k < c_.edge_ao; ++k) {
      Directions dir;
      for (int i = 0; i < kLanes; ++i) {
        const Entry& e = queue_[i < n ? i : 0];
        const std::uint32_t index =
            regular + static_cast<std::uint32_t>(e.sample) * static_cast<std::uint32_t>(c_.edge_ao) +
            static_cast<std::uint32_t>(k);
        const float nrm[3] = {e.nx, e.ny, e.nz};
        float d[3];
        cosine_direction(nrm, unit_float(owen_scramble(van_der_corput(index), seed_u_[e.lane])),
                         unit_float(owen_scramble(sobol2(index), seed_v_[e.lane])), d);
        dir.x[i] = d[0], dir.y[i] = d[1], dir.z[i] = d[2];
      }
      alignas(64) float visible[kLanes];
      packet::trace_occlusion(c_.scene, active, s, dir, visible);
      for (int i = 0; i < kLanes; ++i) {
        float lr = 1.0f, lg = 1.0f, lb = 1.0f;  // ao: the visibility alone
        if (shaded) sky_radiance(c_.light, dir.y[i], lr, lg, lb);
        r[i] += visible[i] * lr, g[i] += visible[i] * lg, b[i] += visible[i] * lb;
      }
    }
    // New mean = (ao·old + Σ extra)/(ao + edge_ao): the correction of the
    // sample's albedo × sky light is (albedo·Σ extra − edge_ao·old)/(ao + edge_ao).
    const float extra = static_cast<float>(c_.edge_ao);
    const float inv = 1.0f / static_cast<float>(c_.ao_samples + c_.edge_ao);
    for (int i = 0; i < n; ++i) {
      const Entry& e = queue_[i];
      sum_r_[e.lane] += (e.ar * r[i] - extra * e.sky_r) * inv;
      sum_g_[e.lane] += (e.ag * g[i] - extra * e.sky_g) * inv;
      sum_b_[e.lane] += (e.ab * b[i] - extra * e.sky_b) * inv;
    }
    for (int i = n; i < count_; ++i) queue_[i - n] = queue_[i];
    count_ -= n;
  }

  const FrameContext& c_;
  alignas(64) std::uint32_t seed_u_[kLanes], seed_v_[kLanes];
  alignas(64) float sum_r_[kLanes], sum_g_[kLanes], sum_b_[kLanes];
  Entry queue_[2 * kLanes];
  int count_ = 0;
};

}  // namespace pathcast::render::kernel
