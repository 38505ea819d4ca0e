// The denoiser (docs/quality.md#denoiser): identity where there is no noise,
// edges kept, exact AOVs untouched, error falling with samples, and frames
// that are pure functions of (scene, pose, frame) with it on.
#include "render/denoise.h"

#include <gtest/gtest.h>
#include <oneapi/tbb/global_control.h>

#include <cmath>
#include <cstring>

#include "render_helpers.h"
#include "scene/atrium.h"

namespace pathcast::render {
namespace {

using testing::colored;

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// A ground of two albedos (0.85 for x < 0, 0.12 for x > 0: an albedo edge
// on one plane) and a box standing on the bright half, the same colour as
// the ground below it (its top's outline is a depth edge only).
scene::SceneGeometry edge_scene() {
  scene::SceneGeometry g;
  g.meshes.push_back(colored(scene::make_plane({{-10, 0, 0}, {0, 1, 0}, 20.0}), {0.85, 0.85, 0.85}));
  g.meshes.push_back(colored(scene::make_plane({{10, 0, 0}, {0, 1, 0}, 20.0}), {0.12, 0.12, 0.12}));
  g.meshes.push_back(colored(scene::make_box({{-5, 0, -2}, {-2, 5, 2}}), {0.85, 0.85, 0.85}));
  return g;
}

// Looking straight down from above the albedo edge.
path::Pose top_pose() {
  const glm::dvec3 eye(0, 14, 0);
  return testing::pose_at(eye, testing::look_at(eye, {0, 0, 0}, {0, 0, -1}), 50.0);
}

Film render(const EmbreeScene& scene, const path::Pose& pose, scene::RenderSettings s, bool denoise,
            int frame = 0, const FrameOptions& options = {}) {
  s.denoise = denoise;
  Film film;
  render_frame(scene, {pose, frame}, s, film, options);
  return film;
}

double rmse(const Film& a, const Film& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.pixel_count(); ++i)
    for (int k = 0; k < 3; ++k) {
      const double d = a.rgba[4 * i + k] - b.rgba[4 * i + k];
      sum += d * d;
    }
  return std::sqrt(sum / static_cast<double>(3 * a.pixel_count()));
}

TEST(Denoise, IsTheIdentityWithoutNoise) {
  // A uniform sky and nothing to occlude it: every sky ray sees the same
  // radiance, so the sky term is exact and the filter must leave it be.
  scene::SceneGeometry g;
  g.meshes.push_back(colored(scene::make_plane({{0, 0, 0}, {0, 1, 0}, 400.0}), {0.6, 0.5, 0.4}));
  scene::Sky sky;
  sky.zenith = sky.horizon = sky.ground = {0.5, 0.6, 0.7};
  const EmbreeScene scene(g, sky, scene::Sun{});
  const glm::dvec3 eye(0, 3, 5);
  const path::Pose pose = testing::pose_at(eye, testing::look_at(eye, {0, 0, -10}), 60.0);
  for (auto integrator : {scene::Integrator::Shaded, scene::Integrator::Ao}) {
    const scene::RenderSettings s = testing::settings(48, 32, integrator, 2, 3);
    const Film raw = render(scene, pose, s, false), filtered = render(scene, pose, s, true);
    for (std::size_t i = 0; i < raw.rgba.size(); ++i)
      ASSERT_NEAR(filtered.rgba[i], raw.rgba[i], 1e-6f * std::max(1.0f, raw.rgba[i])) << i;
  }
}

// Mean signed relative error of `film` against `reference` over the pixels
// next to an edge of the reference's exact AOVs — of albedo when `albedo`,
// else of depth — on the edge's brighter side and on its darker side.
struct EdgeBias {
  double bright = 0.0, dark = 0.0;
  int pixels = 0;
};
EdgeBias edge_bias(const Film& film, const Film& reference, bool albedo) {
  double sum[2] = {0.0, 0.0};
  int count[2] = {0, 0};
  for (int y = 1; y + 1 < film.height; ++y)
    for (int x = 1; x + 1 < film.width; ++x) {
      const std::size_t p = reference.index(x, y);
      const std::size_t q = reference.index(x + 1, y);
      const float zp = reference.depth[p], zq = reference.depth[q];
      const bool edge =
          albedo ? std::abs(reference.albedo[3 * p] - reference.albedo[3 * q]) > 0.3f &&
                       std::abs(zp - zq) < 0.01f * zp
                 : std::abs(zp - zq) > 0.05f * zp && reference.albedo[3 * p] == reference.albedo[3 * q];
      if (!edge || reference.rgba[4 * p] < 1e-3f || reference.rgba[4 * q] < 1e-3f) continue;
      for (std::size_t i : {p, q}) {
        const std::size_t other = i == p ? q : p;
        const int side = reference.rgba[4 * i] > reference.rgba[4 * other] ? 0 : 1;
        sum[side] += (film.rgba[4 * i] - reference.rgba[4 * i]) / reference.rgba[4 * i];
        ++count[side];
      }
    }
  EdgeBias b;
  b.bright = count[0] ? sum[0] / count[0] : 0.0;
  b.dark = count[1] ? sum[1] / count[1] : 0.0;
  b.pixels = count[0] + count[1];
  return b;
}

TEST(Denoise, KeepsAlbedoAndSilhouetteEdgesSharp) {
  // No sun: the picture is the sky term alone, so a blur shows in full.
  scene::Sun no_sun;
  no_sun.intensity = 0.0;
  const EmbreeScene scene(edge_scene(), {}, no_sun);
  // spp 1: every pixel's beauty comes from its centre ray, the same as the
  // reference's, so the only difference is the sky noise and the filter.
  const scene::RenderSettings s = testing::settings(96, 96, scene::Integrator::Shaded, 1, 4);
  scene::RenderSettings converged = s;
  converged.ao_samples = 1024;
  const Film reference = render(scene, top_pose(), converged, false);
  const Film filtered = render(scene, top_pose(), s, true);
  for (bool albedo : {true, false}) {
    SCOPED_TRACE(albedo ? "albedo edge" : "silhouette");
    const EdgeBias b = edge_bias(filtered, reference, albedo);
    ASSERT_GT(b.pixels, 40);
    EXPECT_LT(std::abs(b.bright), 0.02);
    EXPECT_LT(std::abs(b.dark), 0.02);
  }
  // The check can fail: a wide filter without the plane test (the top and
  // the ground beside it face the same way) blurs the box's outline: the
  // ground beside the bright top brightens.
  FrameOptions unguided;
  unguided.denoise.plane_tolerance = 1e9f;
  unguided.denoise.kernel_radius = 2, unguided.denoise.passes = 5;
  const Film blurred = render(scene, top_pose(), s, true, 0, unguided);
  const EdgeBias b = edge_bias(blurred, reference, false);
  EXPECT_GT(b.dark - b.bright, 0.04);
}

TEST(Denoise, NeverChangesDepthNormalsOrAlbedo) {
  const EmbreeScene scene(edge_scene(), {}, {});
  for (auto integrator : {scene::Integrator::Shaded, scene::Integrator::Ao, scene::Integrator::Normals,
                          scene::Integrator::Depth, scene::Integrator::Albedo}) {
    SCOPED_TRACE(std::string(scene::to_string(integrator)));
    const scene::RenderSettings s = testing::settings(40, 30, integrator, 2, 2);
    const Film raw = render(scene, top_pose(), s, false), filtered = render(scene, top_pose(), s, true);
    EXPECT_TRUE(same_bits(raw.depth, filtered.depth));
    EXPECT_TRUE(same_bits(raw.normal, filtered.normal));
    EXPECT_TRUE(same_bits(raw.albedo, filtered.albedo));
    const bool filters = integrator == scene::Integrator::Shaded || integrator == scene::Integrator::Ao;
    EXPECT_EQ(same_bits(raw.rgba, filtered.rgba), !filters);  // the exact integrators are never filtered
    // Coverage (A) is not filtered either.
    for (std::size_t i = 0; i < raw.pixel_count(); ++i)
      ASSERT_EQ(raw.rgba[4 * i + 3], filtered.rgba[4 * i + 3]);
  }
}

scene::SceneGeometry atrium_scene() {
  scene::SceneGeometry g;
  g.meshes = scene::generate_atrium(10'000, 3);
  g.meshes.push_back(colored(scene::make_plane({{0, -0.01, 0}, {0, 1, 0}, 60.0}), {0.4, 0.4, 0.4}));
  g.spheres.push_back({"ball", {1.0, 1.2, 2.0}, 0.8, {0.9, 0.3, 0.2}});
  return g;
}

path::Pose nave_pose(double step = 0.0) {
  const glm::dvec3 eye(0.3 + step, 1.6, 7.5 - step);
  return testing::pose_at(eye, testing::look_at(eye, {-1.0, 2.5, -6.0}), 60.0);
}

TEST(Denoise, ErrorFallsAsSamplesGrowWithAndWithoutIt) {
  const EmbreeScene scene(atrium_scene(), {}, {});
  const Film reference =
      render(scene, nave_pose(), testing::settings(64, 40, scene::Integrator::Shaded, 256, 4), false);
  for (bool denoise : {false, true}) {
    SCOPED_TRACE(denoise ? "denoised" : "raw");
    double previous = INFINITY;
    for (int spp : {1, 4, 16, 64}) {
      const double e = rmse(
          render(scene, nave_pose(), testing::settings(64, 40, scene::Integrator::Shaded, spp, 2), denoise),
          reference);
      EXPECT_LT(e, previous) << "spp " << spp;
      previous = e;
    }
  }
  // And the filter helps where the noise is: at few samples.
  for (int spp : {1, 4}) {
    const scene::RenderSettings s = testing::settings(64, 40, scene::Integrator::Shaded, spp, 2);
    EXPECT_LT(rmse(render(scene, nave_pose(), s, true), reference),
              rmse(render(scene, nave_pose(), s, false), reference))
        << "spp " << spp;
  }
}

// Pixels next to a depth edge of the reference's exact AOVs (a silhouette).
double silhouette_rmse(const Film& film, const Film& reference) {
  double sum = 0.0;
  int count = 0;
  for (int y = 1; y + 1 < film.height; ++y)
    for (int x = 1; x + 1 < film.width; ++x) {
      const std::size_t p = reference.index(x, y);
      bool edge = false;
      for (std::size_t q : {reference.index(x + 1, y), reference.index(x - 1, y), reference.index(x, y + 1),
                            reference.index(x, y - 1)})
        edge |= !(std::abs(reference.depth[p] - reference.depth[q]) < 0.05f * reference.depth[p]);
      if (!edge) continue;
      for (int k = 0; k < 3; ++k) {
        const double d = film.rgba[4 * p + k] - reference.rgba[4 * p + k];
        sum += d * d;
      }
      ++count;
    }
  EXPECT_GT(count, 100);
  return std::sqrt(sum / (3.0 * count));
}

TEST(Denoise, SamplesAcrossASilhouetteGetTheirOwnRays) {
  // The samples of a pixel that hit another surface than its centre stay out
  // of the filter and get edge_ao more sky rays (render/kernel/edge_rays.h):
  // at silhouettes the frame gets closer to the converged one as edge_ao grows,
  // and elsewhere nothing is lost.
  // No sun: the sun term's antialiasing, which no sky ray changes, would hide the difference.
  scene::Sun no_sun;
  no_sun.intensity = 0.0;
  const EmbreeScene scene(atrium_scene(), {}, no_sun);
  const Film reference =
      render(scene, nave_pose(), testing::settings(96, 60, scene::Integrator::Shaded, 256, 4), false);
  const scene::RenderSettings s = testing::settings(96, 60, scene::Integrator::Shaded, 4, 2);
  double previous = INFINITY;
  for (int edge_ao : {0, 8, 32}) {
    FrameOptions options;
    options.denoise.edge_ao = edge_ao;
    const Film film = render(scene, nave_pose(), s, true, 0, options);
    const double e = silhouette_rmse(film, reference);
    EXPECT_LT(e, previous) << "edge_ao " << edge_ao;
    previous = e;
    EXPECT_LT(rmse(film, reference), rmse(render(scene, nave_pose(), s, false), reference));
  }
}

TEST(Denoise, AFrameIsAPureFunctionOfItsInputs) {
  const EmbreeScene scene(atrium_scene(), {}, {});
  const scene::RenderSettings s = testing::settings(45, 33, scene::Integrator::Shaded, 2, 2);
  // Frames 0–9 of a moving camera into one reused Film, against frame 7 alone.
  Film film, seven;
  for (int k = 0; k <= 9; ++k) {
    render_frame(scene, {nave_pose(0.1 * k), k}, s, film);
    if (k == 7) seven = film;
  }
  Film alone;
  render_frame(scene, {nave_pose(0.7), 7}, s, alone);
  EXPECT_TRUE(same_bits(alone.rgba, seven.rgba));
  // Threads, tile sizes and kernels (narrower ones stand in where the CPU lacks them).
  for (int threads : {1, 2})
    for (int tile : {32, 7})
      for (Kernel kernel : {Kernel::Baseline, Kernel::Avx2, Kernel::Avx512}) {
        const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
        FrameOptions options;
        options.tile_size = tile;
        options.kernel = kernel;
        Film other;
        render_frame(scene, {nave_pose(0.7), 7}, s, other, options);
        EXPECT_TRUE(same_bits(alone.rgba, other.rgba))
            << threads << " threads, tile " << tile << ", " << to_string(kernel);
      }
}

TEST(Denoise, AHeldCameraDoesNotFlicker) {
  // Consecutive frames of one pose: the samples do not depend on the frame
  // number, so the frames agree (goal: RMS difference <= 0.005 in sRGB).
  const EmbreeScene scene(atrium_scene(), {}, {});
  for (bool denoise : {false, true}) {
    const scene::RenderSettings s = testing::settings(64, 40, scene::Integrator::Shaded, 2, 2);
    const Film a = render(scene, nave_pose(), s, denoise, 70), b = render(scene, nave_pose(), s, denoise, 71);
    EXPECT_LE(rmse(a, b), 0.005);
  }
}

}  // namespace
}  // namespace pathcast::render
