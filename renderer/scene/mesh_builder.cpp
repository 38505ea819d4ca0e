#include "scene/mesh_builder.h"

#include <cmath>
#include <glm/geometric.hpp>

#include "scene/primitives.h"

namespace pathcast::scene {

std::uint32_t MeshBuilder::vertex(const glm::dvec3& p) {
  const auto index = static_cast<std::uint32_t>(vertices_++);
  if (!counting_) {
    mesh_.positions.push_back(static_cast<float>(p.x));
    mesh_.positions.push_back(static_cast<float>(p.y));
    mesh_.positions.push_back(static_cast<float>(p.z));
  }
  return index;
}

void MeshBuilder::triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  ++triangles_;
  if (!counting_) mesh_.indices.insert(mesh_.indices.end(), {a, b, c});
}

void add_box(MeshBuilder& b, const glm::dvec3& min, const glm::dvec3& max) {
  if (b.counting()) {
    b.count(8, 12);
    return;
  }
  const TriangleMesh box = make_box({min, max});
  std::uint32_t index[8];
  for (std::size_t i = 0; i < 8; ++i) index[i] = b.vertex(box.vertex(i));
  for (std::size_t t = 0; t < 12; ++t)
    b.triangle(index[box.indices[3 * t]], index[box.indices[3 * t + 1]], index[box.indices[3 * t + 2]]);
}

void add_lathe(MeshBuilder& b, const glm::dvec3& base, const std::vector<glm::dvec2>& profile, int segments) {
  const auto rings = static_cast<std::uint32_t>(profile.size());
  const auto n = static_cast<std::uint32_t>(segments);
  if (b.counting()) {
    b.count(static_cast<std::size_t>(rings) * n, 2 * static_cast<std::size_t>(n) * (rings - 1));
    return;
  }
  std::uint32_t first = 0;
  for (std::uint32_t r = 0; r < rings; ++r)
    for (std::uint32_t s = 0; s < n; ++s) {
      const double phi = 2.0 * M_PI * s / n;
      const glm::dvec3 p =
          base + glm::dvec3(profile[r].x * std::cos(phi), profile[r].y, -profile[r].x * std::sin(phi));
      const std::uint32_t i = b.vertex(p);
      if (r == 0 && s == 0) first = i;
    }
  const auto at = [&](std::uint32_t r, std::uint32_t s) { return first + r * n + s % n; };
  // phi grows counter-clockwise seen from above, so (ring r, s) -> (s+1) ->
  // (ring r+1) faces outward.
  for (std::uint32_t r = 0; r + 1 < rings; ++r)
    for (std::uint32_t s = 0; s < n; ++s) b.quad(at(r, s), at(r, s + 1), at(r + 1, s + 1), at(r + 1, s));
}

void add_tube(MeshBuilder& b, const std::vector<glm::dvec3>& path, const std::vector<glm::dvec3>& normal,
              const glm::dvec3& side, double half_width, double inner, double outer) {
  const auto n = static_cast<std::uint32_t>(path.size());
  if (b.counting()) {
    b.count(4 * static_cast<std::size_t>(n), 8 * static_cast<std::size_t>(n - 1) + 4);
    return;
  }
  // Section corners in order around the tube: (-w, inner) (+w, inner) (+w, outer) (-w, outer).
  std::uint32_t first = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const glm::dvec3 lo = path[i] + inner * normal[i], hi = path[i] + outer * normal[i];
    const glm::dvec3 w = half_width * side;
    const std::uint32_t v = b.vertex(lo - w);
    b.vertex(lo + w);
    b.vertex(hi + w);
    b.vertex(hi - w);
    if (i == 0) first = v;
  }
  const auto at = [&](std::uint32_t i, std::uint32_t k) { return first + 4 * i + (k % 4); };
  for (std::uint32_t i = 0; i + 1 < n; ++i)
    for (std::uint32_t k = 0; k < 4; ++k) b.quad(at(i, k), at(i + 1, k), at(i + 1, k + 1), at(i, k + 1));
  b.quad(at(0, 0), at(0, 1), at(0, 2), at(0, 3));
  b.quad(at(n - 1, 3), at(n - 1, 2), at(n - 1, 1), at(n - 1, 0));
}

}  // namespace pathcast::scene
