#include "scene/transform.h"

#include <cmath>
#include <glm/matrix.hpp>
#include <utility>

namespace pathcast::scene {

glm::dmat3 rotation_from_euler_deg(const glm::dvec3& rotate_deg) {
  const glm::dvec3 r = rotate_deg * (M_PI / 180.0);
  const double cx = std::cos(r.x), sx = std::sin(r.x);
  const double cy = std::cos(r.y), sy = std::sin(r.y);
  const double cz = std::cos(r.z), sz = std::sin(r.z);
  // GLM matrices are column-major: m[col][row].
  const glm::dmat3 rx(1, 0, 0, 0, cx, sx, 0, -sx, cx);
  const glm::dmat3 ry(cy, 0, -sy, 0, 1, 0, sy, 0, cy);
  const glm::dmat3 rz(cz, sz, 0, -sz, cz, 0, 0, 0, 1);
  return rz * ry * rx;
}

glm::dmat3 linear_part(const Transform& transform) {
  glm::dmat3 m = rotation_from_euler_deg(transform.rotate_deg);
  m[0] *= transform.scale.x;
  m[1] *= transform.scale.y;
  m[2] *= transform.scale.z;
  return m;
}

glm::dvec3 apply(const Transform& transform, const glm::dvec3& p) {
  return transform.translate + rotation_from_euler_deg(transform.rotate_deg) * (transform.scale * p);
}

bool is_identity(const Transform& transform) {
  return transform.translate == glm::dvec3(0.0) && transform.rotate_deg == glm::dvec3(0.0) &&
         transform.scale == glm::dvec3(1.0);
}

void transform_mesh(TriangleMesh& mesh, const Transform& transform) {
  if (is_identity(transform)) return;
  const glm::dmat3 m = linear_part(transform);
  for (std::size_t i = 0; i < mesh.vertex_count(); ++i) {
    const glm::dvec3 p = transform.translate + m * mesh.vertex(i);
    mesh.positions[3 * i] = static_cast<float>(p.x);
    mesh.positions[3 * i + 1] = static_cast<float>(p.y);
    mesh.positions[3 * i + 2] = static_cast<float>(p.z);
  }
  if (glm::determinant(m) < 0.0)
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
      std::swap(mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]);
}

}  // namespace pathcast::scene
