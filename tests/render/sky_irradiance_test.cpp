// The unoccluded sky irradiance table (render/sky.h, docs/quality.md#denoiser)
// against its definition, (1/π)∫ L_sky(ω) max(0, n·ω) dω, integrated here
// by brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render/sky.h"

namespace pathcast::render {
namespace {

// Cosine-weighted mean of the sky over the hemisphere of a normal with
// vertical component c: a midpoint rule on a fine grid of the disc mapping.
glm::dvec3 brute_force(const Lighting& l, double c) {
  const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
  const double n[3] = {s, c, 0.0}, t[3] = {-c, s, 0.0}, b[3] = {0.0, 0.0, 1.0};
  constexpr int kSteps = 800;
  glm::dvec3 sum(0.0);
  for (int i = 0; i < kSteps; ++i)
    for (int j = 0; j < kSteps; ++j) {
      const double u = (i + 0.5) / kSteps, v = (j + 0.5) / kSteps;
      const double r = std::sqrt(u), phi = 2.0 * std::numbers::pi * v, z = std::sqrt(1.0 - u);
      const double y = r * std::cos(phi) * t[1] + r * std::sin(phi) * b[1] + z * n[1];
      float lr, lg, lb;
      sky_radiance(l, static_cast<float>(y), lr, lg, lb);
      sum += glm::dvec3(lr, lg, lb);
    }
  return sum / static_cast<double>(kSteps * kSteps);
}

TEST(SkyIrradiance, AUniformSkyGivesItsRadianceAtEveryNormal) {
  scene::Sky sky;
  sky.zenith = sky.horizon = sky.ground = {0.3, 0.5, 0.7};
  const Lighting l = Lighting::from(sky, {});
  for (float ny : {-1.0f, -0.7f, -0.01f, 0.0f, 0.33f, 0.9f, 1.0f}) {
    float r, g, b;
    sky_irradiance(l, ny, r, g, b);
    EXPECT_NEAR(r, 0.3f, 1e-5f) << ny;
    EXPECT_NEAR(g, 0.5f, 1e-5f) << ny;
    EXPECT_NEAR(b, 0.7f, 1e-5f) << ny;
  }
}

TEST(SkyIrradiance, MatchesTheIntegralOfTheGradient) {
  scene::Sky sky;
  sky.zenith = {0.25, 0.45, 0.85};
  sky.horizon = {0.8, 0.83, 0.88};
  sky.ground = {0.45, 0.47, 0.35};
  const Lighting l = Lighting::from(sky, {});
  for (double c : {-1.0, -0.6, -0.1, -0.01, 0.0, 0.02, 0.25, 0.7, 0.97, 1.0}) {
    const glm::dvec3 e = brute_force(l, c);
    float r, g, b;
    sky_irradiance(l, static_cast<float>(c), r, g, b);
    EXPECT_NEAR(r, e.x, 2e-4) << c;
    EXPECT_NEAR(g, e.y, 2e-4) << c;
    EXPECT_NEAR(b, e.z, 2e-4) << c;
  }
  // Straight up sees zenith and horizon only; straight down mostly the ground.
  float r, g, b;
  sky_irradiance(l, 1.0f, r, g, b);
  EXPECT_LT(r, 0.8f);
  EXPECT_GT(r, 0.25f);
  sky_irradiance(l, -1.0f, r, g, b);
  EXPECT_NEAR(b, 0.35f, 0.01f);
}

}  // namespace
}  // namespace pathcast::render
