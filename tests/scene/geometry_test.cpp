#include "scene/geometry.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>

namespace pathcast::scene {
namespace {

Object object(Shape shape, std::optional<glm::dvec3> color = std::nullopt) {
  Object o;
  o.shape = std::move(shape);
  o.color = color;
  return o;
}

std::string tiny_obj() {
  const auto dir = std::filesystem::path(PATHCAST_BINARY_DIR) / "test-scratch" / "geometry";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "part.mtl") << "newmtl green\nKd 0.1 0.7 0.2\n";
  std::ofstream(dir / "part.obj") << "mtllib part.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl green\nf 1 2 3\n";
  return (dir / "part.obj").string();
}

// The Error building `d` throws; a test failure when it builds.
Error build_error(const SceneDescription& d) {
  try {
    build_geometry(d);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "the scene built";
  return Error(ExitCode::Internal, "no error");
}

TEST(BuildGeometry, EveryShapeWithItsTransformAndColour) {
  SceneDescription d;
  d.objects.push_back(object(BoxShape{{0, 0, 0}, {1, 1, 1}}));
  d.objects.back().transform.translate = {10, 0, 0};
  d.objects.push_back(object(PlaneShape{{0, 0, 0}, {0, 1, 0}, 2.0}, glm::dvec3(0.1, 0.2, 0.3)));
  d.objects.push_back(object(SphereShape{{1, 0, 0}, 0.5}));
  d.objects.back().transform.rotate_deg = {0, 0, 90};
  d.objects.back().transform.scale = glm::dvec3(2.0);
  d.objects.push_back(object(MeshFile{tiny_obj()}));
  d.objects.push_back(object(MeshFile{tiny_obj()}, glm::dvec3(1, 1, 0)));
  d.objects.back().name = "yellow";

  const SceneGeometry g = build_geometry(d);
  ASSERT_EQ(g.meshes.size(), 4u);
  ASSERT_EQ(g.spheres.size(), 1u);
  EXPECT_EQ(g.triangle_count(), 12u + 2u + 1u + 1u);
  EXPECT_EQ(g.meshes[0].color, kDefaultColor);
  EXPECT_EQ(g.meshes[0].vertex(0), glm::dvec3(10, 0, 0));
  EXPECT_EQ(g.meshes[1].color, glm::dvec3(0.1, 0.2, 0.3));
  // Sphere: centre (1,0,0) scaled by 2 -> (2,0,0), rotated 90° about z -> (0,2,0); radius doubled.
  EXPECT_NEAR(glm::length(g.spheres[0].center - glm::dvec3(0, 2, 0)), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(g.spheres[0].radius, 1.0);
  EXPECT_NEAR(g.meshes[2].color.g, 0.7, 1e-6);        // the file's material colour
  EXPECT_EQ(g.meshes[3].color, glm::dvec3(1, 1, 0));  // the object's colour wins
  EXPECT_EQ(g.meshes[3].name, "yellow");
  EXPECT_EQ(g.meshes[0].name, "box 0");
}

TEST(BuildGeometry, TheAtriumKeepsItsPaletteUnlessGivenAColour) {
  SceneDescription d;
  d.objects.push_back(object(AtriumShape{10'000, 1}));
  d.objects.push_back(object(AtriumShape{10'000, 1}, glm::dvec3(0.5)));
  d.objects.back().transform.translate = {100, 0, 0};
  const SceneGeometry g = build_geometry(d);
  const std::size_t parts = g.meshes.size() / 2;
  ASSERT_GT(parts, 3u);
  EXPECT_NE(g.meshes[0].color, g.meshes[1].color);
  for (std::size_t i = parts; i < g.meshes.size(); ++i) EXPECT_EQ(g.meshes[i].color, glm::dvec3(0.5));
  EXPECT_NEAR(g.meshes[parts].vertex(0).x - g.meshes[0].vertex(0).x, 100.0, 1e-4);
}

TEST(BuildGeometry, ErrorsCarryTheObjectsPlaceAndTheInnerMessage) {
  SceneDescription d;
  d.objects.push_back(object(MeshFile{"/nonexistent/dir/bunny.obj"}));
  d.objects.back().where = {"scene.yaml", 7, 5};
  const Error e = build_error(d);
  EXPECT_EQ(e.code(), ExitCode::NoInput);
  EXPECT_EQ(e.where().file, "scene.yaml");
  EXPECT_EQ(e.where().line, 7);
  EXPECT_EQ(e.formatted(), "scene.yaml:7:5: /nonexistent/dir/bunny.obj: cannot open mesh file");
}

TEST(BuildGeometry, SpheresTakeOnlyUniformScales) {
  SceneDescription d;
  d.objects.push_back(object(SphereShape{{0, 0, 0}, 1.0}));
  d.objects.back().transform.scale = {1, 2, 1};
  d.objects.back().where = {"s.yaml", 3, 1};
  const Error e = build_error(d);
  EXPECT_EQ(e.code(), ExitCode::DataError);
  EXPECT_NE(e.message().find("uniform scale"), std::string::npos);
}

TEST(BuildGeometry, AZeroScaleDropsTheFlattenedTrianglesAndCountsThem) {
  SceneDescription d;
  d.objects.push_back(object(BoxShape{{0, 0, 0}, {1, 1, 1}}));
  d.objects.back().transform.scale = {1, 0, 1};  // the sides collapse, top and bottom remain
  const SceneGeometry g = build_geometry(d);
  EXPECT_EQ(g.triangle_count(), 4u);
  EXPECT_EQ(g.degenerate_dropped, 8u);
  // A plane flattened onto a line leaves nothing: an error.
  SceneDescription flat;
  flat.objects.push_back(object(PlaneShape{{0, 0, 0}, {0, 1, 0}, 1.0}));
  flat.objects.back().transform.scale = {1, 1, 0};
  EXPECT_THROW(build_geometry(flat), Error);
}

}  // namespace
}  // namespace pathcast::scene
