#include "scene/primitives.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <string>

namespace pathcast::scene {

namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string str(const glm::dvec3& v) {
  return "[" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + "]";
}

void push(TriangleMesh& mesh, const glm::dvec3& p) {
  mesh.positions.push_back(static_cast<float>(p.x));
  mesh.positions.push_back(static_cast<float>(p.y));
  mesh.positions.push_back(static_cast<float>(p.z));
}

}  // namespace

TriangleMesh make_box(const BoxShape& box) {
  if (!finite(box.min) || !finite(box.max)) throw_data_error({}, "box: min and max must be finite numbers");
  if (!(box.min.x < box.max.x && box.min.y < box.max.y && box.min.z < box.max.z))
    throw_data_error(
        {}, "box: expected min < max on every axis, found min " + str(box.min) + " max " + str(box.max));
  TriangleMesh mesh;
  mesh.name = "box";
  // Vertex i has x from bit 0, y from bit 1, z from bit 2 (0 = min, 1 = max).
  for (int i = 0; i < 8; ++i)
    push(mesh,
         {(i & 1) ? box.max.x : box.min.x, (i & 2) ? box.max.y : box.min.y, (i & 4) ? box.max.z : box.min.z});
  // Each face as a quad, counter-clockwise seen from outside.
  static constexpr std::uint32_t kQuads[6][4] = {
      {0, 4, 6, 2},  // -x
      {1, 3, 7, 5},  // +x
      {0, 1, 5, 4},  // -y
      {2, 6, 7, 3},  // +y
      {0, 2, 3, 1},  // -z
      {4, 5, 7, 6},  // +z
  };
  for (const auto& q : kQuads) mesh.indices.insert(mesh.indices.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
  return mesh;
}

TriangleMesh make_plane(const PlaneShape& plane) {
  if (!finite(plane.point) || !finite(plane.normal))
    throw_data_error({}, "plane: point and normal must be finite numbers");
  const double length = glm::length(plane.normal);
  if (!(length > 0.0)) throw_data_error({}, "plane: normal must not be the zero vector");
  if (!(plane.size > 0.0) || !std::isfinite(plane.size))
    throw_data_error({}, "plane: expected size > 0, found " + std::to_string(plane.size));
  const glm::dvec3 n = plane.normal / length;
  // Tangent from the world axis least aligned with n: deterministic and stable.
  const glm::dvec3 axis = std::abs(n.x) <= std::abs(n.y) && std::abs(n.x) <= std::abs(n.z)
                              ? glm::dvec3(1, 0, 0)
                          : std::abs(n.y) <= std::abs(n.z) ? glm::dvec3(0, 1, 0)
                                                           : glm::dvec3(0, 0, 1);
  const glm::dvec3 u = glm::normalize(glm::cross(axis, n)) * (0.5 * plane.size);
  const glm::dvec3 v = glm::cross(n, u);  // |v| = |u|; (u, v, n) right-handed
  TriangleMesh mesh;
  mesh.name = "plane";
  push(mesh, plane.point - u - v);
  push(mesh, plane.point + u - v);
  push(mesh, plane.point + u + v);
  push(mesh, plane.point - u + v);
  mesh.indices = {0, 1, 2, 0, 2, 3};
  return mesh;
}

Sphere make_sphere(const SphereShape& sphere) {
  if (!finite(sphere.center)) throw_data_error({}, "sphere: center must be finite numbers");
  if (!(sphere.radius > 0.0) || !std::isfinite(sphere.radius))
    throw_data_error({}, "sphere: expected radius > 0, found " + std::to_string(sphere.radius));
  Sphere s;
  s.name = "sphere";
  s.center = sphere.center;
  s.radius = sphere.radius;
  return s;
}

}  // namespace pathcast::scene
