#include "render/frame_renderer.h"

#include <string>

#include <tbb/parallel_for.h>

#include "render/packet.h"
#include "render/sampling.h"

namespace pathcast::render {

namespace {

using packet::Directions;
using packet::kLanes;
using packet::Mask;
using packet::Points;
using packet::Surface;

// Random dimensions of a pixel (SPEC §6): 0/1 scramble the pixel-sample
// sequence, 2/3 the sky-occlusion directions of each beauty sample.
enum Dimension : int { kPixelX = 0, kPixelY = 1, kSkyU = 2, kSkyV = 3 };

struct FrameContext {
  RTCScene scene;
  const glm::vec3* albedo;
  Lighting light;
  PinholeCamera::Basis camera;
  scene::Integrator integrator;
  int spp;
  int ao_samples;
  int frame;
  float extent;
  float depth_scale;  // depth ramp: grey = 1 / (1 + Z·depth_scale)
  Film* film;
};

// Accumulated beauty of a packet's pixels.
struct alignas(64) Beauty {
  float r[kLanes] = {}, g[kLanes] = {}, b[kLanes] = {};
  float hits[kLanes] = {};
};

// Pixel of lane j in a 4×4 block at (bx, by).
inline int lane_x(int bx, int j) { return bx + (j & 3); }
inline int lane_y(int by, int j) { return by + (j >> 2); }

// Direct sun light and sky light of the hit lanes, both as irradiance-like
// factors that multiply the albedo (see the shaded integrator below).
void shade_lighting(const FrameContext& c, const Surface& s, int bx, int by, int sample, float light_r[kLanes],
                    float light_g[kLanes], float light_b[kLanes], float sky_visible[kLanes]) {
  Mask hit;
  for (int j = 0; j < kLanes; ++j) {
    hit.lane[j] = s.hit[j];
    light_r[j] = light_g[j] = light_b[j] = 0.0f;
    sky_visible[j] = 0.0f;
  }
  if (c.integrator == scene::Integrator::Shaded) {
    Mask lit;
    Directions to_sun;
    alignas(64) float cosine[kLanes];
    for (int j = 0; j < kLanes; ++j) {
      cosine[j] = s.nx[j] * c.light.to_sun.x + s.ny[j] * c.light.to_sun.y + s.nz[j] * c.light.to_sun.z;
      lit.lane[j] = s.hit[j] && cosine[j] > 0.0f ? -1 : 0;
      to_sun.x[j] = c.light.to_sun.x, to_sun.y[j] = c.light.to_sun.y, to_sun.z[j] = c.light.to_sun.z;
    }
    if (lit.any()) {
      alignas(64) float visible[kLanes];
      packet::trace_occlusion(c.scene, lit, s, to_sun, visible);
      for (int j = 0; j < kLanes; ++j) {
        const float e = visible[j] * cosine[j];
        light_r[j] = c.light.sun_radiance.x * e;
        light_g[j] = c.light.sun_radiance.y * e;
        light_b[j] = c.light.sun_radiance.z * e;
      }
    }
  }
  if (c.ao_samples <= 0 || !hit.any()) return;
  // Per-pixel digital shifts of the (0,2)-sequence over the occlusion rays.
  alignas(64) std::uint32_t shift_u[kLanes], shift_v[kLanes];
  for (int j = 0; j < kLanes; ++j) {
    const int x = lane_x(bx, j), y = lane_y(by, j);
    shift_u[j] = random_bits(c.frame, x, y, sample, kSkyU);
    shift_v[j] = random_bits(c.frame, x, y, sample, kSkyV);
  }
  alignas(64) float sky_r[kLanes] = {}, sky_g[kLanes] = {}, sky_b[kLanes] = {};
  for (int k = 0; k < c.ao_samples; ++k) {
    const std::uint32_t bu = van_der_corput(static_cast<std::uint32_t>(k));
    const std::uint32_t bv = sobol2(static_cast<std::uint32_t>(k));
    Directions dir;
    for (int j = 0; j < kLanes; ++j) {
      const float n[3] = {s.nx[j], s.ny[j], s.nz[j]};
      float d[3];
      cosine_direction(n, unit_float(bu ^ shift_u[j]), unit_float(bv ^ shift_v[j]), d);
      dir.x[j] = d[0], dir.y[j] = d[1], dir.z[j] = d[2];
    }
    alignas(64) float visible[kLanes];
    packet::trace_occlusion(c.scene, hit, s, dir, visible);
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
    if (c.integrator == scene::Integrator::Shaded) {
      // Cosine-weighted sampling: the mean of visible sky radiance estimates
      // (1/π)∫ L_sky V cos dω, the sky's share of the outgoing radiance / albedo.
      light_r[j] += sky_r[j] * inv, light_g[j] += sky_g[j] * inv, light_b[j] += sky_b[j] * inv;
    }
  }
}

// Adds one beauty sample of every lane to `beauty`.
void shade_sample(const FrameContext& c, const Surface& s, int bx, int by, int sample, Beauty& beauty) {
  alignas(64) float lr[kLanes], lg[kLanes], lb[kLanes], sky_visible[kLanes];
  const bool needs_rays = c.integrator == scene::Integrator::Shaded || c.integrator == scene::Integrator::Ao;
  if (needs_rays) shade_lighting(c, s, bx, by, sample, lr, lg, lb, sky_visible);
  for (int j = 0; j < kLanes; ++j) {
    float r, g, b;
    if (!s.hit[j]) {
      sky_radiance(c.light, s.dir_y[j], r, g, b);
    } else {
      beauty.hits[j] += 1.0f;
      switch (c.integrator) {
        case scene::Integrator::Shaded:
          r = s.ar[j] * lr[j], g = s.ag[j] * lg[j], b = s.ab[j] * lb[j];
          break;
        case scene::Integrator::Ao:
          r = g = b = c.ao_samples > 0 ? sky_visible[j] : 1.0f;
          break;
        case scene::Integrator::Normals:
          r = 0.5f * s.nx[j] + 0.5f, g = 0.5f * s.ny[j] + 0.5f, b = 0.5f * s.nz[j] + 0.5f;
          break;
        case scene::Integrator::Depth:
          r = g = b = 1.0f / (1.0f + s.depth[j] * c.depth_scale);
          break;
        default:  // Albedo
          r = s.ar[j], g = s.ag[j], b = s.ab[j];
          break;
      }
    }
    beauty.r[j] += r, beauty.g[j] += g, beauty.b[j] += b;
  }
}

void write_aovs(const FrameContext& c, const Mask& inside, const Surface& s, int bx, int by) {
  Film& film = *c.film;
  for (int j = 0; j < kLanes; ++j) {
    if (!inside.lane[j]) continue;
    const std::size_t i = film.index(lane_x(bx, j), lane_y(by, j));
    film.depth[i] = s.depth[j];
    film.normal[3 * i] = s.nx[j], film.normal[3 * i + 1] = s.ny[j], film.normal[3 * i + 2] = s.nz[j];
    film.albedo[3 * i] = s.ar[j], film.albedo[3 * i + 1] = s.ag[j], film.albedo[3 * i + 2] = s.ab[j];
  }
}

// One 4×4 block whose top-left pixel is (bx, by); lanes outside [x_end, y_end) are inactive.
void render_block(const FrameContext& c, int bx, int by, int x_end, int y_end) {
  Mask inside;
  Points centre;
  for (int j = 0; j < kLanes; ++j) {
    const int x = lane_x(bx, j), y = lane_y(by, j);
    inside.lane[j] = x < x_end && y < y_end ? -1 : 0;
    centre.sx[j] = static_cast<float>(x) + 0.5f;
    centre.sy[j] = static_cast<float>(y) + 0.5f;
  }
  Surface surface;
  Beauty beauty;
  if (c.spp == 1) {
    packet::trace_primary(c.scene, c.camera, c.albedo, c.extent, inside, centre, surface);
    write_aovs(c, inside, surface, bx, by);
    shade_sample(c, surface, bx, by, 0, beauty);
  } else {
    // Z, N and albedo come from an extra ray through the pixel centre (SPEC §7).
    packet::trace_primary(c.scene, c.camera, c.albedo, c.extent, inside, centre, surface);
    write_aovs(c, inside, surface, bx, by);
    alignas(64) std::uint32_t shift_x[kLanes], shift_y[kLanes];
    for (int j = 0; j < kLanes; ++j) {
      shift_x[j] = random_bits(c.frame, lane_x(bx, j), lane_y(by, j), 0, kPixelX);
      shift_y[j] = random_bits(c.frame, lane_x(bx, j), lane_y(by, j), 0, kPixelY);
    }
    for (int sample = 0; sample < c.spp; ++sample) {
      const std::uint32_t ux = van_der_corput(static_cast<std::uint32_t>(sample));
      const std::uint32_t uy = sobol2(static_cast<std::uint32_t>(sample));
      Points points;
      for (int j = 0; j < kLanes; ++j) {
        points.sx[j] = static_cast<float>(lane_x(bx, j)) + unit_float(ux ^ shift_x[j]);
        points.sy[j] = static_cast<float>(lane_y(by, j)) + unit_float(uy ^ shift_y[j]);
      }
      packet::trace_primary(c.scene, c.camera, c.albedo, c.extent, inside, points, surface);
      shade_sample(c, surface, bx, by, sample, beauty);
    }
  }
  Film& film = *c.film;
  const float inv = 1.0f / static_cast<float>(c.spp);
  for (int j = 0; j < kLanes; ++j) {
    if (!inside.lane[j]) continue;
    const std::size_t i = film.index(lane_x(bx, j), lane_y(by, j));
    film.rgba[4 * i] = beauty.r[j] * inv;
    film.rgba[4 * i + 1] = beauty.g[j] * inv;
    film.rgba[4 * i + 2] = beauty.b[j] * inv;
    film.rgba[4 * i + 3] = beauty.hits[j] * inv;
  }
}

void check(bool ok, const std::string& message) {
  if (!ok) throw Error(ExitCode::Internal, "render_frame: " + message);
}

}  // namespace

void render_frame(const EmbreeScene& scene, const path::Pose& pose, const scene::RenderSettings& settings,
                  int frame_number, Film& film, const FrameOptions& options) {
  check(settings.width >= 1 && settings.height >= 1, "image size must be at least 1×1");
  check(settings.spp >= 1, "spp must be at least 1");
  check(settings.ao_samples >= 0, "ao_samples must not be negative");
  check(options.tile_size >= 1, "tile size must be at least 1");
  const PinholeCamera camera(pose, settings.width, settings.height);
  if (film.width != settings.width || film.height != settings.height) film.resize(settings.width, settings.height);

  FrameContext c{scene.handle(),
                 scene.albedo_table(),
                 scene.lighting(),
                 camera.basis(),
                 settings.integrator,
                 settings.spp,
                 settings.ao_samples,
                 frame_number,
                 static_cast<float>(scene.extent()),
                 static_cast<float>(10.0 / scene.extent()),
                 &film};

  const int tile = options.tile_size;
  const int tiles_x = (settings.width + tile - 1) / tile;
  const int tiles_y = (settings.height + tile - 1) / tile;
  tbb::parallel_for(0, tiles_x * tiles_y, [&](int t) {
    const int x0 = (t % tiles_x) * tile, y0 = (t / tiles_x) * tile;
    const int x1 = std::min(x0 + tile, settings.width), y1 = std::min(y0 + tile, settings.height);
    for (int by = y0; by < y1; by += 4)
      for (int bx = x0; bx < x1; bx += 4) render_block(c, bx, by, x1, y1);
  });
}

}  // namespace pathcast::render
