#include "interop/conventions.h"

#include <cmath>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "path/quaternion.h"

namespace pathcast::interop {

std::optional<UpAxis> parse_up_axis(std::string_view name) {
  if (name == "y" || name == "Y") return UpAxis::Y;
  if (name == "z" || name == "Z") return UpAxis::Z;
  return std::nullopt;
}

std::string_view to_string(UpAxis up) { return up == UpAxis::Y ? "y" : "z"; }

glm::dquat world_from_source(UpAxis up) {
  if (up == UpAxis::Y) return {1.0, 0.0, 0.0, 0.0};
  // −90° about X: (cos(−45°), sin(−45°), 0, 0).
  const double h = std::sqrt(0.5);
  return {h, -h, 0.0, 0.0};
}

namespace {

double frobenius(const glm::dmat3& m) {
  double s = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) s += m[c][r] * m[c][r];
  return std::sqrt(s);
}

}  // namespace

std::optional<glm::dmat3> closest_rotation(const glm::dmat3& m) {
  const double det = glm::determinant(m);
  const double size = frobenius(m);
  if (!std::isfinite(det) || !(size > 0.0) || !(det > 1e-12 * size * size * size)) return std::nullopt;
  glm::dmat3 x = m;
  for (int k = 0; k < 100; ++k) {
    const glm::dmat3 inv_t = glm::transpose(glm::inverse(x));
    // Scaling (Higham 1986) makes the first steps converge fast for any
    // overall scale; once close it is ≈ 1 and the plain iteration finishes.
    const double gamma = std::sqrt(frobenius(inv_t) / frobenius(x));
    const glm::dmat3 next = 0.5 * (gamma * x + inv_t / gamma);
    const double change = frobenius(next - x);
    x = next;
    if (change < 1e-15) break;
  }
  return x;
}

void canonicalise_signs(std::vector<glm::dquat>& qs) {
  if (qs.empty()) return;
  if (qs[0].w < 0.0) qs[0] = -qs[0];
  path::canonicalise(qs);
}

}  // namespace pathcast::interop
