#include "scene/primitives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "scene/transform.h"

namespace pathcast::scene {
namespace {

glm::dvec3 face_normal(const TriangleMesh& m, std::size_t t) {
  const glm::dvec3 a = m.vertex(m.indices[3 * t]), b = m.vertex(m.indices[3 * t + 1]),
                   c = m.vertex(m.indices[3 * t + 2]);
  return glm::cross(b - a, c - a);
}
glm::dvec3 face_centre(const TriangleMesh& m, std::size_t t) {
  return (m.vertex(m.indices[3 * t]) + m.vertex(m.indices[3 * t + 1]) + m.vertex(m.indices[3 * t + 2])) / 3.0;
}

TEST(Box, TwelveOutwardTrianglesCoveringTheSurface) {
  const BoxShape box{{-1, 0, 2}, {3, 1, 4}};
  const TriangleMesh m = make_box(box);
  ASSERT_EQ(m.triangle_count(), 12u);
  EXPECT_EQ(m.vertex_count(), 8u);
  EXPECT_NO_THROW(validate_mesh(m, "box"));
  const glm::dvec3 centre = 0.5 * (box.min + box.max);
  double area = 0;
  for (std::size_t t = 0; t < 12; ++t) {
    const glm::dvec3 n = face_normal(m, t);
    area += 0.5 * glm::length(n);
    EXPECT_GT(glm::dot(n, face_centre(m, t) - centre), 0.0) << "triangle " << t << " faces inward";
    // Axis-aligned: exactly one non-zero normal component.
    EXPECT_EQ((n.x != 0) + (n.y != 0) + (n.z != 0), 1);
  }
  EXPECT_NEAR(area, 2 * (4 * 1 + 4 * 2 + 1 * 2), 1e-12);
}

TEST(Box, MinNotBelowMaxIsADataError) {
  try {
    make_box({{0, 0, 0}, {1, 0, 1}});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::DataError);
    EXPECT_NE(e.message().find("min < max"), std::string::npos);
  }
}

TEST(Plane, SquareOfTheGivenSideFacingTheNormal) {
  const PlaneShape plane{{1, 2, 3}, {0, 0, -2}, 4.0};
  const TriangleMesh m = make_plane(plane);
  ASSERT_EQ(m.triangle_count(), 2u);
  double area = 0;
  for (std::size_t t = 0; t < 2; ++t) {
    const glm::dvec3 n = face_normal(m, t);
    area += 0.5 * glm::length(n);
    EXPECT_NEAR(glm::dot(glm::normalize(n), glm::dvec3(0, 0, -1)), 1.0, 1e-12);
  }
  EXPECT_NEAR(area, 16.0, 1e-9);
  glm::dvec3 mean(0.0);
  for (std::size_t i = 0; i < 4; ++i) {
    mean += m.vertex(i) / 4.0;
    EXPECT_NEAR(m.vertex(i).z, 3.0, 1e-12);
    EXPECT_NEAR(glm::length(m.vertex(i) - plane.point), 2.0 * std::sqrt(2.0),
                1e-6);  // corners of a 4×4 square
  }
  EXPECT_NEAR(glm::length(mean - plane.point), 0.0, 1e-6);
}

TEST(Plane, InvalidNormalOrSizeIsADataError) {
  EXPECT_THROW(make_plane({{0, 0, 0}, {0, 0, 0}, 1.0}), Error);
  EXPECT_THROW(make_plane({{0, 0, 0}, {0, 1, 0}, 0.0}), Error);
  EXPECT_THROW(make_plane({{0, 0, 0}, {0, 1, 0}, -3.0}), Error);
  EXPECT_THROW(make_sphere({{0, 0, 0}, 0.0}), Error);
  EXPECT_THROW(make_sphere({{0, NAN, 0}, 1.0}), Error);
}

TEST(Transform, EulerAnglesAreRzRyRxCounterClockwise) {
  const auto rotate = [](glm::dvec3 deg, glm::dvec3 v) { return rotation_from_euler_deg(deg) * v; };
  const auto near = [](glm::dvec3 a, glm::dvec3 b) { return glm::length(a - b) < 1e-12; };
  EXPECT_TRUE(near(rotate({90, 0, 0}, {0, 1, 0}), {0, 0, 1}));  // about +X: y -> z
  EXPECT_TRUE(near(rotate({0, 90, 0}, {0, 0, 1}), {1, 0, 0}));  // about +Y: z -> x
  EXPECT_TRUE(near(rotate({0, 0, 90}, {1, 0, 0}), {0, 1, 0}));  // about +Z: x -> y
  // Order: X first, then Y, then Z (R = Rz·Ry·Rx). x -(Rx 90)-> x -(Ry 90)-> -z -(Rz 90)-> -z.
  EXPECT_TRUE(near(rotate({90, 90, 90}, {1, 0, 0}), {0, 0, -1}));
  // y -(Rx 90)-> z -(Ry 90)-> x -(Rz 90)-> y.
  EXPECT_TRUE(near(rotate({90, 90, 90}, {0, 1, 0}), {0, 1, 0}));
}

TEST(Transform, ScaleThenRotateThenTranslate) {
  Transform t;
  t.translate = {10, 0, 0};
  t.rotate_deg = {0, 0, 90};
  t.scale = {2, 3, 4};
  // p = (1,1,1) -> scale (2,3,4) -> Rz90 (-3,2,4) -> +translate (7,2,4).
  const glm::dvec3 p = apply(t, {1, 1, 1});
  EXPECT_NEAR(glm::length(p - glm::dvec3(7, 2, 4)), 0.0, 1e-12);
}

TEST(Transform, MirroringKeepsTrianglesFacingOutward) {
  TriangleMesh m = make_box({{-1, -1, -1}, {1, 1, 1}});
  Transform t;
  t.scale = {-1, 1, 1};
  transform_mesh(m, t);
  for (std::size_t i = 0; i < m.triangle_count(); ++i)
    EXPECT_GT(glm::dot(face_normal(m, i), face_centre(m, i)), 0.0);
}

TEST(Degenerate, ZeroAreaTrianglesAreDroppedAndCounted) {
  TriangleMesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0};
  m.indices = {0, 1, 2, 0, 1, 3, 1, 1, 2, 2, 1, 0};  // good, collinear, repeated vertex, good (reversed)
  EXPECT_EQ(drop_degenerate_triangles(m), 2u);
  EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 0}));
  // Tiny but real triangles are kept at any scale.
  TriangleMesh tiny;
  tiny.positions = {0, 0, 0, 1e-6f, 0, 0, 0, 1e-6f, 0};
  tiny.indices = {0, 1, 2};
  EXPECT_EQ(drop_degenerate_triangles(tiny), 0u);
}

TEST(Validation, IndicesOutOfRangeAndNonFiniteVerticesAreDataErrors) {
  TriangleMesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  m.indices = {0, 1, 3};
  try {
    validate_mesh(m, "thing.obj");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::DataError);
    EXPECT_NE(e.message().find("thing.obj"), std::string::npos);
    EXPECT_NE(e.message().find("vertex 3"), std::string::npos);
  }
  m.indices = {0, 1, 2};
  m.positions[4] = INFINITY;
  EXPECT_THROW(validate_mesh(m, "x"), Error);
}

}  // namespace
}  // namespace pathcast::scene
