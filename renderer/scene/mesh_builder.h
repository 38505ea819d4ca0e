// MeshBuilder: appends vertices and triangles to one TriangleMesh, or — in
// counting mode — only counts them, so a generator can size its tessellation
// to a triangle budget without building anything (used by the atrium).
// The shape emitters below know their own counts and skip all maths when
// counting.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "scene/geometry.h"

namespace pathcast::scene {

class MeshBuilder {
 public:
  explicit MeshBuilder(bool counting) : counting_(counting) {}

  bool counting() const { return counting_; }
  std::size_t triangles() const { return triangles_; }
  std::size_t vertices() const { return vertices_; }

  std::uint32_t vertex(const glm::dvec3& p);
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);
  void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c,
            std::uint32_t d) {  // a b c d counter-clockwise
    triangle(a, b, c);
    triangle(a, c, d);
  }
  // For emitters in counting mode.
  void count(std::size_t vertices, std::size_t triangles) {
    vertices_ += vertices;
    triangles_ += triangles;
  }

  TriangleMesh& mesh() { return mesh_; }

 private:
  bool counting_;
  std::size_t vertices_ = 0;
  std::size_t triangles_ = 0;
  TriangleMesh mesh_;
};

// An axis-aligned box: 12 triangles.
void add_box(MeshBuilder& b, const glm::dvec3& min, const glm::dvec3& max);

// A surface of revolution about the vertical axis through `base`: the
// profile is a polyline of (radius, height) points, swept in `segments`
// steps around. 2·segments·(profile.size()−1) triangles, no caps.
void add_lathe(MeshBuilder& b, const glm::dvec3& base, const std::vector<glm::dvec2>& profile, int segments);

// A tube of rectangular section along a polyline `path`. At each path point
// the section spans ±half_width along `side` and [inner, outer] along the
// point's own `normal[i]` (both unit, side ⟂ normal). 8·(n−1) + 4 triangles.
void add_tube(MeshBuilder& b, const std::vector<glm::dvec3>& path, const std::vector<glm::dvec3>& normal,
              const glm::dvec3& side, double half_width, double inner, double outer);

// A grid over the parametric patch p(s, t), s, t in [0, 1]: 2·ns·nt triangles.
template <typename F>
void add_patch(MeshBuilder& b, int ns, int nt, F&& p) {
  if (b.counting()) {
    b.count(static_cast<std::size_t>(ns + 1) * (nt + 1), 2 * static_cast<std::size_t>(ns) * nt);
    return;
  }
  const std::uint32_t first = b.vertex(p(0.0, 0.0));
  for (int j = 0; j <= nt; ++j)
    for (int i = 0; i <= ns; ++i)
      if (i || j) b.vertex(p(static_cast<double>(i) / ns, static_cast<double>(j) / nt));
  const auto at = [&](int i, int j) { return first + static_cast<std::uint32_t>(j * (ns + 1) + i); };
  for (int j = 0; j < nt; ++j)
    for (int i = 0; i < ns; ++i) b.quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
}

}  // namespace pathcast::scene
