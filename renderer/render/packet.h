// 16-wide ray packets for the frame renderer (internal to render/).
// Each lane is computed from its own inputs only, with the same instruction
// sequence on every lane, so a pixel never depends on its packet neighbours.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <embree3/rtcore.h>

#include "render/camera.h"
#include "render/sky.h"

namespace pathcast::render::packet {

constexpr int kLanes = 16;
constexpr float kInfinity = std::numeric_limits<float>::infinity();

// Embree's valid mask: −1 = active lane, 0 = inactive.
struct alignas(64) Mask {
  int lane[kLanes];
  bool any() const {
    for (int j = 0; j < kLanes; ++j)
      if (lane[j]) return true;
    return false;
  }
};

// Image-plane points of a packet: lane j samples (sx[j], sy[j]) in pixels.
struct alignas(64) Points {
  float sx[kLanes];
  float sy[kLanes];
};

// Fills every lane (inactive ones too, so Embree never sees garbage).
inline void set_ray(RTCRay16& ray, int j, const float o[3], const float d[3], float tfar) {
  ray.org_x[j] = o[0];
  ray.org_y[j] = o[1];
  ray.org_z[j] = o[2];
  ray.dir_x[j] = d[0];
  ray.dir_y[j] = d[1];
  ray.dir_z[j] = d[2];
  ray.tnear[j] = 0.0f;
  ray.tfar[j] = tfar;
  ray.time[j] = 0.0f;
  ray.mask[j] = ~0u;  // Debian's Embree tests ray masks
  ray.id[j] = static_cast<unsigned>(j);
  ray.flags[j] = 0;
}

// What the renderer needs to know about the primary hit of each lane.
struct alignas(64) Surface {
  int hit[kLanes];                                   // −1 hit, 0 miss or inactive (a Mask)
  float dir_y[kLanes];                               // primary direction y (sky on a miss)
  float depth[kLanes];                               // view depth, +inf on a miss
  float nx[kLanes], ny[kLanes], nz[kLanes];          // unit normal facing the ray (0 on a miss)
  float ar[kLanes], ag[kLanes], ab[kLanes];          // albedo (0 on a miss)
  float ox[kLanes], oy[kLanes], oz[kLanes];          // origin for secondary rays, off the surface
};

// Casts the primary rays of the active lanes through the image-plane points
// and describes what they hit. `extent` is the scene size: the offset of
// secondary-ray origins scales with it and with the hit's distance from the
// world origin (float spacing grows with both).
inline void trace_primary(RTCScene scene, const PinholeCamera::Basis& cam, const glm::vec3* albedo, float extent,
                          const Mask& active, const Points& points, Surface& s) {
  alignas(64) RTCRayHit16 rh;
  alignas(64) float inv_length[kLanes];
  for (int j = 0; j < kLanes; ++j) {
    const float fx = points.sx[j] * cam.two_over_width - 1.0f;
    const float fy = 1.0f - points.sy[j] * cam.two_over_height;
    float d[3];
    for (int k = 0; k < 3; ++k) d[k] = fx * cam.right[k] + fy * cam.up[k] + cam.forward[k];
    const float inv = 1.0f / std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int k = 0; k < 3; ++k) d[k] *= inv;
    inv_length[j] = inv;  // view depth = t·inv (the forward component of D is 1)
    set_ray(rh.ray, j, cam.origin, d, kInfinity);
    rh.hit.geomID[j] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][j] = RTC_INVALID_GEOMETRY_ID;
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  rtcIntersect16(active.lane, scene, &context, &rh);

  const float offset_scale = 2e-5f;
  for (int j = 0; j < kLanes; ++j) {
    const float dx = rh.ray.dir_x[j], dy = rh.ray.dir_y[j], dz = rh.ray.dir_z[j];
    s.dir_y[j] = dy;
    const bool hit = active.lane[j] && rh.hit.geomID[j] != RTC_INVALID_GEOMETRY_ID;
    s.hit[j] = hit ? -1 : 0;
    if (!hit) {
      s.depth[j] = kInfinity;
      s.nx[j] = s.ny[j] = s.nz[j] = 0.0f;
      s.ar[j] = s.ag[j] = s.ab[j] = 0.0f;
      s.ox[j] = s.oy[j] = s.oz[j] = 0.0f;
      continue;
    }
    const float t = rh.ray.tfar[j];
    s.depth[j] = t * inv_length[j];
    float nx = rh.hit.Ng_x[j], ny = rh.hit.Ng_y[j], nz = rh.hit.Ng_z[j];
    const float length2 = nx * nx + ny * ny + nz * nz;
    if (length2 > 0.0f && std::isfinite(length2)) {
      const float inv = 1.0f / std::sqrt(length2);
      nx *= inv, ny *= inv, nz *= inv;
    } else {  // no usable normal: face the viewer
      nx = -dx, ny = -dy, nz = -dz;
    }
    if (nx * dx + ny * dy + nz * dz > 0.0f) nx = -nx, ny = -ny, nz = -nz;  // face the ray
    s.nx[j] = nx, s.ny[j] = ny, s.nz[j] = nz;
    const glm::vec3& a = albedo[rh.hit.geomID[j]];
    s.ar[j] = a.x, s.ag[j] = a.y, s.ab[j] = a.z;
    const float px = cam.origin[0] + t * dx, py = cam.origin[1] + t * dy, pz = cam.origin[2] + t * dz;
    const float eps = offset_scale * (extent + std::max(std::abs(px), std::max(std::abs(py), std::abs(pz))));
    s.ox[j] = px + eps * nx, s.oy[j] = py + eps * ny, s.oz[j] = pz + eps * nz;
  }
}

// Occlusion rays from the surface origins of the active lanes along dir
// (per lane, 3 × 16 floats SoA); visible[j] = 1 when the ray escapes.
struct alignas(64) Directions {
  float x[kLanes], y[kLanes], z[kLanes];
};
inline void trace_occlusion(RTCScene scene, const Mask& active, const Surface& s, const Directions& dir,
                            float visible[kLanes]) {
  alignas(64) RTCRay16 ray;
  for (int j = 0; j < kLanes; ++j) {
    const float o[3] = {s.ox[j], s.oy[j], s.oz[j]};
    const float d[3] = {dir.x[j], dir.y[j], dir.z[j]};
    set_ray(ray, j, o, d, kInfinity);
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);  // incoherent
  rtcOccluded16(active.lane, scene, &context, &ray);
  // Embree sets tfar to −inf for occluded rays.
  for (int j = 0; j < kLanes; ++j) visible[j] = active.lane[j] && ray.tfar[j] >= 0.0f ? 1.0f : 0.0f;
}

}  // namespace pathcast::render::packet
