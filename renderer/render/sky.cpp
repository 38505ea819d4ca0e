// The unoccluded sky irradiance table of Lighting (docs/quality.md#denoiser):
// what the denoiser divides the sky term by, so that it filters the open
// fraction of the sky.
#include "render/sky.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pathcast::render {

namespace {

// The sky gradient of sky_radiance, in double.
glm::dvec3 radiance(const Lighting& l, double y) {
  const double s = 1.0 - std::min(std::max(y, 0.0), 1.0);
  const double w_up = 1.0 - s * s * s;
  const double t = std::min(std::max(-y * 50.0, 0.0), 1.0);
  const double w_down = t * t * (3.0 - 2.0 * t);
  const glm::dvec3 zenith(l.zenith), horizon(l.horizon), ground(l.ground);
  return horizon + (zenith - horizon) * w_up + (ground - horizon) * w_down;
}

// ∫₀^2π max(0, n·ω) dφ over the circle of directions ω with vertical
// component y, for a unit normal with vertical component c: with
// a = √(1−c²)·√(1−y²) and b = c·y it is ∫ max(0, a·cos φ + b) dφ.
double azimuth_integral(double y, double c) {
  const double a = std::sqrt(std::max(0.0, 1.0 - c * c)) * std::sqrt(std::max(0.0, 1.0 - y * y));
  const double b = c * y;
  if (b >= a) return 2.0 * std::numbers::pi * b;
  if (b <= -a) return 0.0;
  return 2.0 * (std::sqrt(a * a - b * b) + b * std::acos(-b / a));
}

// Gauss–Legendre nodes and weights on [0, 1] (Newton's method on P_n).
constexpr int kNodes = 24;
struct Quadrature {
  double x[kNodes], w[kNodes];
  Quadrature() {
    for (int i = 0; i < kNodes; ++i) {
      double z = std::cos(std::numbers::pi * (i + 0.75) / (kNodes + 0.5)), dp = 1.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = z;
        for (int k = 2; k <= kNodes; ++k) {
          const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
          p0 = p1, p1 = p2;
        }
        dp = kNodes * (z * p1 - p0) / (z * z - 1.0);
        const double step = p1 / dp;
        z -= step;
        if (std::abs(step) < 1e-15) break;
      }
      x[i] = 0.5 * (1.0 - z);
      w[i] = 1.0 / ((1.0 - z * z) * dp * dp);  // 2/((1−z²)P'²) halved for [0, 1]
    }
  }
};

}  // namespace

// E(c) = (1/π) ∫ L(y) · azimuth_integral(y, c) dy over y in [−1, 1], split
// where either factor has a kink (y = 0, −0.02 for the sky; y = ±√(1−c²),
// where the normal's horizon touches the circle) and integrated piece by
// piece by Gauss–Legendre after the substitution y = y₀ + (y₁−y₀)(3u²−2u³),
// which flattens the square-root behaviour at the pieces' ends.
void fill_sky_irradiance(Lighting& l) {
  static const Quadrature q;
  for (int i = 0; i <= kIrradianceBins; ++i) {
    const double c = -1.0 + 2.0 * i / kIrradianceBins;
    const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
    double cuts[6] = {-1.0, -s, -0.02, 0.0, s, 1.0};
    std::sort(cuts, cuts + 6);
    glm::dvec3 sum(0.0);
    for (int p = 0; p < 5; ++p) {
      const double y0 = cuts[p], y1 = cuts[p + 1];
      if (!(y1 > y0)) continue;
      for (int k = 0; k < kNodes; ++k) {
        const double u = q.x[k];
        const double y = y0 + (y1 - y0) * u * u * (3.0 - 2.0 * u);
        const double dy = (y1 - y0) * 6.0 * u * (1.0 - u);
        sum += (q.w[k] * dy * azimuth_integral(y, c)) * radiance(l, y);
      }
    }
    const glm::dvec3 e = sum / std::numbers::pi;
    l.irradiance[0][i] = static_cast<float>(e.x);
    l.irradiance[1][i] = static_cast<float>(e.y);
    l.irradiance[2][i] = static_cast<float>(e.z);
  }
}

}  // namespace pathcast::render
