// Lighting in the renderer's float form: the sky gradient of docs/formats.md#sky and the
// sun, precomputed once per scene.
#pragma once

#include <algorithm>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace pathcast::render {

// Entries of the sky-irradiance table: one per 2/kIrradianceBins of n_y.
constexpr int kIrradianceBins = 256;

struct Lighting;
// Fills Lighting::irradiance from the sky colours (render/sky.cpp).
void fill_sky_irradiance(Lighting& l);

struct Lighting {
  glm::vec3 zenith{0.0f}, horizon{0.0f}, ground{0.0f};
  glm::vec3 to_sun{0.0f, 1.0f, 0.0f};  // unit, towards the sun (= −direction of travel)
  glm::vec3 sun_radiance{0.0f};        // colour × intensity
  // The unoccluded sky's irradiance over π, (1/π)∫ L_sky(ω) max(0, n·ω) dω,
  // for n_y = −1 + 2i/kIrradianceBins: what the sky term of an open surface
  // is (the gradient depends on ω_y alone, so it depends on n_y alone).
  float irradiance[3][kIrradianceBins + 1] = {};

  static Lighting from(const scene::Sky& sky, const scene::Sun& sun) {
    Lighting l;
    l.zenith = glm::vec3(sky.zenith);
    l.horizon = glm::vec3(sky.horizon);
    l.ground = glm::vec3(sky.ground);
    const double length = glm::length(sun.direction);
    l.to_sun = length > 0.0 ? glm::vec3(-sun.direction / length) : glm::vec3(0.0f, 1.0f, 0.0f);
    l.sun_radiance = glm::vec3(sun.color * sun.intensity);
    fill_sky_irradiance(l);
    return l;
  }
};

// Sky radiance seen along a unit direction with vertical component y: the
// ground colour below the horizon and a horizon → zenith blend above,
// w = 1 − (1 − y)³ (steep near the horizon, flat at the zenith). A thin band
// of 0.02 below the horizon blends ground into horizon so the horizon line is
// a smooth function of y, not a step.
inline void sky_radiance(const Lighting& l, float y, float& r, float& g, float& b) {
  // Branch-free (vectorisable): above the horizon w_down is exactly 0, below it w_up is.
  const float s = 1.0f - std::min(std::max(y, 0.0f), 1.0f);
  const float w_up = 1.0f - s * s * s;
  const float t = std::min(std::max(-y * 50.0f, 0.0f), 1.0f);
  const float w_down = t * t * (3.0f - 2.0f * t);  // smoothstep
  r = l.horizon.x + (l.zenith.x - l.horizon.x) * w_up + (l.ground.x - l.horizon.x) * w_down;
  g = l.horizon.y + (l.zenith.y - l.horizon.y) * w_up + (l.ground.y - l.horizon.y) * w_down;
  b = l.horizon.z + (l.zenith.z - l.horizon.z) * w_up + (l.ground.z - l.horizon.z) * w_down;
}

// The unoccluded sky irradiance over π at a normal whose vertical component
// is ny, linearly interpolated in Lighting::irradiance (plain arithmetic, no
// libm: the same bits on every lane and kernel).
inline void sky_irradiance(const Lighting& l, float ny, float& r, float& g, float& b) {
  const float f = (std::min(std::max(ny, -1.0f), 1.0f) + 1.0f) * (0.5f * static_cast<float>(kIrradianceBins));
  const int i = std::min(static_cast<int>(f), kIrradianceBins - 1);
  const float t = f - static_cast<float>(i);
  r = l.irradiance[0][i] + t * (l.irradiance[0][i + 1] - l.irradiance[0][i]);
  g = l.irradiance[1][i] + t * (l.irradiance[1][i + 1] - l.irradiance[1][i]);
  b = l.irradiance[2][i] + t * (l.irradiance[2][i + 1] - l.irradiance[2][i]);
}

}  // namespace pathcast::render
