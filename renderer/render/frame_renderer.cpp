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

bool casts_secondary_rays(scene::Integrator integrator) {
  return integrator == scene::Integrator::Shaded || integrator == scene::Integrator::Ao;
}

// Sun and sky light at the hit lanes, as factors of the albedo:
// light = sun·max(0, n·l)·V_sun + (1/N)·Σ V_k·L_sky(ω_k) (shaded only), and
// sky_visible = the unoccluded fraction of the N cosine-weighted rays.
// Cosine-weighted sampling makes the plain mean of the visible sky radiance
// an estimate of (1/π)∫ L_sky·V·cos dω.
void light_and_occlusion(const FrameContext& c, const Surface& s, int bx, int by, int sample, float lr[kLanes],
                         float lg[kLanes], float lb[kLanes], float sky_visible[kLanes]) {
  for (int j = 0; j < kLanes; ++j) lr[j] = lg[j] = lb[j] = sky_visible[j] = 0.0f;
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
        lr[j] = c.light.sun_radiance.x * e, lg[j] = c.light.sun_radiance.y * e, lb[j] = c.light.sun_radiance.z * e;
      }
    }
  }
  if (c.ao_samples <= 0 || !s.hit.any()) return;
  // Per-pixel digital shifts of the (0,2)-sequence over the occlusion rays.
  alignas(64) std::uint32_t shift_u[kLanes], shift_v[kLanes];
  for (int j = 0; j < kLanes; ++j) {
    shift_u[j] = random_bits(c.frame, lane_x(bx, j), lane_y(by, j), sample, kSkyU);
    shift_v[j] = random_bits(c.frame, lane_x(bx, j), lane_y(by, j), sample, kSkyV);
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
    if (shaded) lr[j] += sky_r[j] * inv, lg[j] += sky_g[j] * inv, lb[j] += sky_b[j] * inv;
  }
}

// Adds one beauty sample of every lane to `beauty`: the integrator's value
// where the ray hit, the sky where it missed.
void shade_sample(const FrameContext& c, const Surface& s, int bx, int by, int sample, Beauty& beauty) {
  alignas(64) float r[kLanes], g[kLanes], b[kLanes];
  switch (c.integrator) {
    case scene::Integrator::Shaded:
    case scene::Integrator::Ao: {
      alignas(64) float lr[kLanes], lg[kLanes], lb[kLanes], sky_visible[kLanes];
      light_and_occlusion(c, s, bx, by, sample, lr, lg, lb, sky_visible);
      if (c.integrator == scene::Integrator::Shaded) {
        for (int j = 0; j < kLanes; ++j) r[j] = s.ar[j] * lr[j], g[j] = s.ag[j] * lg[j], b[j] = s.ab[j] * lb[j];
      } else {
        const float open = c.ao_samples > 0 ? 0.0f : 1.0f;  // no rays: nothing is known to occlude
        for (int j = 0; j < kLanes; ++j) r[j] = g[j] = b[j] = sky_visible[j] + open;
      }
      break;
    }
    case scene::Integrator::Normals:
      for (int j = 0; j < kLanes; ++j)
        r[j] = 0.5f * s.nx[j] + 0.5f, g[j] = 0.5f * s.ny[j] + 0.5f, b[j] = 0.5f * s.nz[j] + 0.5f;
      break;
    case scene::Integrator::Depth:
      // A grey ramp: 1 at the camera, 1/2 at a tenth of the scene's size.
      for (int j = 0; j < kLanes; ++j) r[j] = g[j] = b[j] = 1.0f / (1.0f + s.depth[j] * c.depth_scale);
      break;
    case scene::Integrator::Albedo:
      for (int j = 0; j < kLanes; ++j) r[j] = s.ar[j], g[j] = s.ag[j], b[j] = s.ab[j];
      break;
  }
  for (int j = 0; j < kLanes; ++j) {
    float sr, sg, sb;
    sky_radiance(c.light, s.dir_y[j], sr, sg, sb);
    const bool hit = s.hit.lane[j] != 0;
    beauty.r[j] += hit ? r[j] : sr;
    beauty.g[j] += hit ? g[j] : sg;
    beauty.b[j] += hit ? b[j] : sb;
    beauty.hits[j] += hit ? 1.0f : 0.0f;
  }
}

// Writes the lanes of a block that lie inside [.., x_end) × [.., y_end), row by row.
template <typename F>
void for_each_inside(int bx, int by, int x_end, int y_end, F&& f) {
  const int columns = std::min(4, x_end - bx), rows = std::min(4, y_end - by);
  for (int r = 0; r < rows; ++r)
    for (int col = 0; col < columns; ++col) f(4 * r + col, bx + col, by + r);
}

void write_aovs(const FrameContext& c, const Surface& s, int bx, int by, int x_end, int y_end) {
  Film& film = *c.film;
  for_each_inside(bx, by, x_end, y_end, [&](int j, int x, int y) {
    const std::size_t i = film.index(x, y);
    film.depth[i] = s.depth[j];
    film.normal[3 * i] = s.nx[j], film.normal[3 * i + 1] = s.ny[j], film.normal[3 * i + 2] = s.nz[j];
    film.albedo[3 * i] = s.ar[j], film.albedo[3 * i + 1] = s.ag[j], film.albedo[3 * i + 2] = s.ab[j];
  });
}

// One 4×4 block whose top-left pixel is (bx, by); lanes outside [x_end, y_end) are inactive.
void render_block(const FrameContext& c, int bx, int by, int x_end, int y_end) {
  Mask inside;
  Points centre;
  for (int j = 0; j < kLanes; ++j) {
    const int x = lane_x(bx, j), y = lane_y(by, j);
    inside.lane[j] = (x < x_end) & (y < y_end) ? -1 : 0;
    centre.sx[j] = static_cast<float>(x) + 0.5f;
    centre.sy[j] = static_cast<float>(y) + 0.5f;
  }
  const bool origins = casts_secondary_rays(c.integrator);
  Surface surface;
  Beauty beauty;
  // The pixel-centre ray gives Z, N and albedo (SPEC §7); with spp = 1 it is
  // also the one beauty sample, otherwise it is cast in addition.
  packet::trace_primary(c.scene, c.camera, c.albedo, c.extent, inside, centre, origins && c.spp == 1, surface);
  write_aovs(c, surface, bx, by, x_end, y_end);
  if (c.spp == 1) {
    shade_sample(c, surface, bx, by, 0, beauty);
  } else {
    alignas(64) std::uint32_t shift_x[kLanes], shift_y[kLanes];
    for (int j = 0; j < kLanes; ++j) {
      shift_x[j] = random_bits(c.frame, lane_x(bx, j), lane_y(by, j), 0, kPixelX);
      shift_y[j] = random_bits(c.frame, lane_x(bx, j), lane_y(by, j), 0, kPixelY);
    }
    for (int sample = 0; sample < c.spp; ++sample) {
      // Sample `sample` of the pixel's digitally shifted (0,2)-sequence.
      const std::uint32_t ux = van_der_corput(static_cast<std::uint32_t>(sample));
      const std::uint32_t uy = sobol2(static_cast<std::uint32_t>(sample));
      Points points;
      for (int j = 0; j < kLanes; ++j) {
        points.sx[j] = static_cast<float>(lane_x(bx, j)) + unit_float(ux ^ shift_x[j]);
        points.sy[j] = static_cast<float>(lane_y(by, j)) + unit_float(uy ^ shift_y[j]);
      }
      packet::trace_primary(c.scene, c.camera, c.albedo, c.extent, inside, points, origins, surface);
      shade_sample(c, surface, bx, by, sample, beauty);
    }
  }
  Film& film = *c.film;
  const float inv = 1.0f / static_cast<float>(c.spp);
  for_each_inside(bx, by, x_end, y_end, [&](int j, int x, int y) {
    float* p = &film.rgba[4 * film.index(x, y)];
    p[0] = beauty.r[j] * inv, p[1] = beauty.g[j] * inv, p[2] = beauty.b[j] * inv, p[3] = beauty.hits[j] * inv;
  });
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
