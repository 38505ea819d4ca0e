// The framing distance: every corner of the box in view from every azimuth,
// and no farther than needed.
#include "generate/framing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

namespace pathcast::generate {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The largest |y/z| and |x/z|/aspect of the box's corners over all azimuths,
// as a fraction of tan(fov/2).
double fill(const SceneBox& box, double distance, double fov, double aspect, double elevation) {
  double worst = 0.0;
  const double t = std::tan(0.5 * fov * kPi / 180.0), e = elevation * kPi / 180.0;
  for (int a = 0; a < 72; ++a) {
    const double phi = 2 * kPi * a / 72;
    const glm::dvec3 cam = box.centre() + distance * glm::dvec3(std::cos(e) * std::sin(phi), std::sin(e),
                                                                std::cos(e) * std::cos(phi));
    const glm::dvec3 f = glm::normalize(box.centre() - cam);
    const glm::dvec3 r = glm::normalize(glm::cross(f, glm::dvec3(0, 1, 0))), u = glm::cross(r, f);
    for (int c = 0; c < 8; ++c) {
      const glm::dvec3 d = box.corner(c) - cam;
      const double z = glm::dot(d, f);
      worst =
          std::max({worst, std::abs(glm::dot(d, u)) / z / t, std::abs(glm::dot(d, r)) / z / (t * aspect)});
    }
  }
  return worst;
}

TEST(Framing, EveryCornerFillsAtMostNinetyPercentOfTheImageAndOneJustReachesIt) {
  const SceneBox flat{{-10, 0, -12}, {10, 9, 12}};
  const double d = framing_distance(flat, 50.0, 16.0 / 9.0, 25.0, true);
  EXPECT_LE(fill(flat, d, 50.0, 16.0 / 9.0, 25.0), 0.9 + 1e-9);
  EXPECT_GE(fill(flat, d, 50.0, 16.0 / 9.0, 25.0), 0.9 - 1e-6);
  // A flat scene needs less than the sphere around it.
  EXPECT_LT(d, framing_distance(flat, 50.0));
  // A narrower lens stands farther off.
  EXPECT_GT(framing_distance(flat, 30.0, 16.0 / 9.0, 25.0, true), d);
}

TEST(Framing, TheSphereDistanceFillsTheVerticalFieldOfView) {
  const SceneBox box{{-1, -1, -1}, {1, 1, 1}};
  EXPECT_NEAR(framing_distance(box, 60.0), std::sqrt(3.0) / 0.5, 1e-12);
}

}  // namespace
}  // namespace pathcast::generate
