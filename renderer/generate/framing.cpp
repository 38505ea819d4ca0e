#include "generate/framing.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace pathcast::generate {

double SceneBox::radius() const { return 0.5 * glm::length(max - min); }

double framing_distance(const SceneBox& box, double fov_deg) {
  const double half = 0.5 * fov_deg * std::numbers::pi / 180.0;
  // A box of no size (one point) still needs a distance to look from.
  const double r = box.radius() > 0.0 ? box.radius() : 1.0;
  return r / std::sin(half);
}

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kMargin = 0.9;  // of the image's half-width and half-height
constexpr int kAzimuths = 72;

bool frames_box(const SceneBox& box, const glm::dvec3& camera, double tan_v, double tan_h) {
  const glm::dvec3 centre = box.centre();
  const glm::dvec3 f = glm::normalize(centre - camera);
  const glm::dvec3 r = glm::normalize(glm::cross(f, glm::dvec3(0, 1, 0))), u = glm::cross(r, f);
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 d = box.corner(c) - camera;
    const double z = glm::dot(d, f);
    if (z <= 0.0 || std::abs(glm::dot(d, u)) > tan_v * z || std::abs(glm::dot(d, r)) > tan_h * z)
      return false;
  }
  return true;
}

}  // namespace

double framing_distance(const SceneBox& box, double fov_deg, double aspect, double elevation_deg,
                        bool all_around) {
  const double tan_v = kMargin * std::tan(0.5 * fov_deg * kDeg), tan_h = tan_v * aspect;
  const double e = elevation_deg * kDeg;
  auto frames_at = [&](double distance) {
    for (int a = 0; a < (all_around ? kAzimuths : 1); ++a) {
      const double phi = 2.0 * std::numbers::pi * a / kAzimuths;
      const glm::dvec3 dir{std::cos(e) * std::sin(phi), std::sin(e), std::cos(e) * std::cos(phi)};
      if (!frames_box(box, box.centre() + distance * dir, tan_v, tan_h)) return false;
    }
    return true;
  };
  // The sphere's distance frames the box with the margin; bisect below it.
  double hi = framing_distance(box, fov_deg) / kMargin, lo = 0.0;
  if (!frames_at(hi)) return hi;
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    (frames_at(mid) ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace pathcast::generate
