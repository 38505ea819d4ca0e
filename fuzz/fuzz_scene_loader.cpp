// Fuzz target: scene text -> io::parse_scene (docs/formats.md#scene-files) and, for every scene
// it accepts, the geometry, the Embree scene and tiny frames of it.
//
// Bad text must be rejected with a one-line pathcast::Error pointing into the
// text. A scene the loader accepts must keep the loader's promises (ranges of
// scene_loader.h, finite values, valid transforms, one shape per object), read
// the same twice, and — when it is cheap to build (no mesh files: they are the
// file system's, not the text's; at most a small atrium) — build into finite,
// in-range, non-degenerate geometry or fail with a one-line error at an
// object, and render into a finite Film under every integrator (docs/outputs.md#channels:
// beauty finite and >= 0, Z > 0 and +inf only on a miss, N unit on a hit).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <limits>
#include <string>
#include <string_view>
#include <variant>

#include "fuzz_check.h"
#include "fuzz_loader.h"
#include "io/diagnostics.h"
#include "io/scene_loader.h"
#include "render/embree_scene.h"
#include "render/film.h"
#include "render/frame_renderer.h"
#include "scene/atrium.h"
#include "scene/geometry.h"

namespace {

using namespace pathcast;
namespace sc = pathcast::scene;

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool in_range(const glm::dvec3& v) {
  return finite(v) && std::abs(v.x) <= io::kMaxSceneCoordinate && std::abs(v.y) <= io::kMaxSceneCoordinate &&
         std::abs(v.z) <= io::kMaxSceneCoordinate;
}

bool colour(const glm::dvec3& c) { return in_range(c) && c.x >= 0 && c.y >= 0 && c.z >= 0; }

// A direction the renderer can normalise: |d| is a positive finite number
// and d/|d| is a unit vector (a denormal vector has |d| = 0 in doubles).
bool normalisable(const glm::dvec3& d) {
  const double n = glm::length(d);
  if (!(n > 0.0) || !std::isfinite(n)) return false;
  return std::abs(glm::length(d / n) - 1.0) < 1e-12;
}

// What the loader promises about every scene it accepts (scene_loader.h).
void check_description(const sc::SceneDescription& s) {
  PATHCAST_FUZZ_CHECK(colour(s.sky.zenith) && colour(s.sky.horizon) && colour(s.sky.ground), "sky colour");
  PATHCAST_FUZZ_CHECK(in_range(s.sun.direction) && normalisable(s.sun.direction),
                      "sun direction cannot be normalised");
  PATHCAST_FUZZ_CHECK(colour(s.sun.color), "sun colour");
  PATHCAST_FUZZ_CHECK(
      std::isfinite(s.sun.intensity) && s.sun.intensity >= 0 && s.sun.intensity <= io::kMaxSceneCoordinate,
      "sun intensity");
  const sc::RenderSettings& r = s.render;
  PATHCAST_FUZZ_CHECK(r.width >= 1 && r.width <= io::kMaxImageSide, "width");
  PATHCAST_FUZZ_CHECK(r.height >= 1 && r.height <= io::kMaxImageSide, "height");
  PATHCAST_FUZZ_CHECK(r.spp >= 1 && r.spp <= io::kMaxSpp, "spp");
  PATHCAST_FUZZ_CHECK(r.ao_samples >= 0 && r.ao_samples <= io::kMaxAoSamples, "ao_samples");
  PATHCAST_FUZZ_CHECK(r.shutter >= 0.0 && r.shutter <= 1.0, "shutter outside [0, 1]");
  PATHCAST_FUZZ_CHECK(sc::parse_integrator(sc::to_string(r.integrator)) == r.integrator, "integrator");

  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const sc::Object& o = s.objects[i];
    const std::string at = "objects[" + std::to_string(i) + "]";
    PATHCAST_FUZZ_CHECK(o.where.line >= 1 && o.where.column >= 1, at + ": no place for its errors");
    const sc::Transform& t = o.transform;
    PATHCAST_FUZZ_CHECK(in_range(t.translate) && in_range(t.rotate_deg), at + ": transform out of range");
    PATHCAST_FUZZ_CHECK(in_range(t.scale) && t.scale.x != 0 && t.scale.y != 0 && t.scale.z != 0,
                        at + ": scale zero or out of range");
    if (o.color) PATHCAST_FUZZ_CHECK(colour(*o.color), at + ": colour");
    std::visit(
        [&](const auto& shape) {
          using T = std::decay_t<decltype(shape)>;
          if constexpr (std::is_same_v<T, sc::MeshFile>) {
            PATHCAST_FUZZ_CHECK(!shape.path.empty(), at + ": empty mesh path");
          } else if constexpr (std::is_same_v<T, sc::SphereShape>) {
            PATHCAST_FUZZ_CHECK(in_range(shape.center), at + ": sphere centre");
            PATHCAST_FUZZ_CHECK(shape.radius > 0 && shape.radius <= io::kMaxSceneCoordinate, at + ": radius");
            const glm::dvec3 a = glm::abs(t.scale);
            PATHCAST_FUZZ_CHECK(a.x == a.y && a.y == a.z, at + ": a sphere under a non-uniform scale");
          } else if constexpr (std::is_same_v<T, sc::BoxShape>) {
            PATHCAST_FUZZ_CHECK(in_range(shape.min) && in_range(shape.max), at + ": box corners");
            PATHCAST_FUZZ_CHECK(
                shape.min.x < shape.max.x && shape.min.y < shape.max.y && shape.min.z < shape.max.z,
                at + ": box min not below max");
          } else if constexpr (std::is_same_v<T, sc::PlaneShape>) {
            PATHCAST_FUZZ_CHECK(in_range(shape.point), at + ": plane point");
            PATHCAST_FUZZ_CHECK(in_range(shape.normal) && normalisable(shape.normal),
                                at + ": plane normal cannot be normalised");
            PATHCAST_FUZZ_CHECK(shape.size > 0 && shape.size <= io::kMaxSceneCoordinate, at + ": plane size");
          } else {
            PATHCAST_FUZZ_CHECK(
                shape.triangles >= sc::kAtriumMinTriangles && shape.triangles <= sc::kAtriumMaxTriangles,
                at + ": atrium budget");
          }
        },
        o.shape);
  }
}

bool same(const sc::SceneDescription& a, const sc::SceneDescription& b) {
  if (a.objects.size() != b.objects.size() || a.sky.zenith != b.sky.zenith ||
      a.sun.direction != b.sun.direction || a.render.width != b.render.width ||
      a.render.spp != b.render.spp || a.render.integrator != b.render.integrator)
    return false;
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const sc::Object &p = a.objects[i], &q = b.objects[i];
    if (p.shape.index() != q.shape.index() || p.transform.translate != q.transform.translate ||
        p.transform.scale != q.transform.scale || p.color != q.color || p.name != q.name)
      return false;
  }
  return true;
}

// Bounded work per input: mesh files are not read (their contents are not
// the input; fuzz the importers separately), atria only at their smallest.
bool cheap_to_build(const sc::SceneDescription& s) {
  if (s.objects.size() > 64) return false;
  int atria = 0;
  for (const sc::Object& o : s.objects) {
    if (std::holds_alternative<sc::MeshFile>(o.shape)) return false;
    if (const auto* a = std::get_if<sc::AtriumShape>(&o.shape))
      if (++atria > 1 || a->triangles > 12000) return false;
  }
  return true;
}

void check_geometry(const sc::SceneGeometry& g) {
  for (const sc::TriangleMesh& m : g.meshes) {
    PATHCAST_FUZZ_CHECK(m.triangle_count() > 0, "an empty mesh reaches the renderer: " + m.name);
    for (float v : m.positions) PATHCAST_FUZZ_CHECK(std::isfinite(v), "non-finite vertex in " + m.name);
    for (std::uint32_t i : m.indices)
      PATHCAST_FUZZ_CHECK(i < m.vertex_count(), "index out of range in " + m.name);
    for (std::size_t t = 0; t < m.triangle_count(); ++t)
      PATHCAST_FUZZ_CHECK(!sc::is_degenerate(m.vertex(m.indices[3 * t]), m.vertex(m.indices[3 * t + 1]),
                                             m.vertex(m.indices[3 * t + 2])),
                          "a zero-area triangle reaches the renderer in " + m.name);
    PATHCAST_FUZZ_CHECK(finite(m.color) && m.color.x >= 0 && m.color.y >= 0 && m.color.z >= 0, "mesh colour");
  }
  for (const sc::Sphere& s : g.spheres) {
    PATHCAST_FUZZ_CHECK(finite(s.center) && std::isfinite(s.radius) && s.radius > 0, "sphere " + s.name);
    PATHCAST_FUZZ_CHECK(
        std::isfinite(static_cast<float>(s.radius)) && std::isfinite(static_cast<float>(s.center.x)) &&
            std::isfinite(static_cast<float>(s.center.y)) && std::isfinite(static_cast<float>(s.center.z)),
        "sphere not finite in float: " + s.name);
  }
}

void check_film(const render::Film& f, const char* what) {
  const std::string at = std::string(" (") + what + ")";
  for (std::size_t i = 0; i < f.pixel_count(); ++i) {
    for (int c = 0; c < 4; ++c) {
      const float v = f.rgba[4 * i + c];
      PATHCAST_FUZZ_CHECK(std::isfinite(v) && v >= 0.0f, "beauty not finite and >= 0" + at);
    }
    PATHCAST_FUZZ_CHECK(f.rgba[4 * i + 3] <= 1.0f, "coverage above 1" + at);
    const float z = f.depth[i];
    // 0 is a real depth: a camera exactly on a surface (the origin pose on a
    // ground plane) hits it at distance 0 with RTC_SCENE_FLAG_ROBUST.
    PATHCAST_FUZZ_CHECK(!std::isnan(z) && z >= 0.0f, "depth NaN or negative" + at);
    const float* n = &f.normal[3 * i];
    const float* a = &f.albedo[3 * i];
    for (int c = 0; c < 3; ++c)
      PATHCAST_FUZZ_CHECK(std::isfinite(n[c]) && std::isfinite(a[c]), "normal or albedo not finite" + at);
    if (std::isfinite(z)) {
      const float len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
      PATHCAST_FUZZ_CHECK(std::abs(len2 - 1.0f) < 1e-3f, "normal of a hit not unit" + at);
    }
  }
}

path::Pose pose(const glm::dvec3& position, const glm::dquat& q) {
  path::Pose p;
  p.position = position;
  p.orientation = q;
  p.fov_deg = 60.0;
  return p;
}

// Tiny frames from the origin and from outside the bounds looking at their
// centre, under every integrator: the shading of whatever was accepted.
void render_frames(const sc::SceneDescription& description, const sc::SceneGeometry& geometry) {
  const render::EmbreeScene scene(geometry, description.sky, description.sun);
  const render::SceneStats& st = scene.stats();
  const glm::dvec3 centre = st.empty ? glm::dvec3(0.0) : 0.5 * (st.bounds_min + st.bounds_max);
  const glm::dvec3 eye = centre + glm::dvec3(0.3, 0.4, 1.0) * scene.extent();
  // Looking from eye towards the centre (camera basis r, u, -f of docs/formats.md#orientation-forms).
  const glm::dvec3 f = glm::normalize(centre - eye);
  const glm::dvec3 r = glm::normalize(glm::cross(f, glm::dvec3(0, 1, 0)));
  const glm::dquat towards = glm::normalize(glm::quat_cast(glm::dmat3(r, glm::cross(r, f), -f)));
  sc::RenderSettings s = description.render;
  s.width = 8;
  s.height = 6;
  s.spp = std::min(s.spp, 2);
  s.ao_samples = std::min(s.ao_samples, 2);
  for (sc::Integrator integrator : {sc::Integrator::Shaded, sc::Integrator::Ao, sc::Integrator::Normals,
                                    sc::Integrator::Depth, sc::Integrator::Albedo}) {
    s.integrator = integrator;
    for (const path::Pose& p : {pose({0, 0, 0}, {1, 0, 0, 0}), pose(eye, towards)}) {
      render::Film film;
      render::render_frame(scene, {p, 3}, s, film);
      check_film(film, std::string(sc::to_string(integrator)).c_str());
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  io::Diagnostics diagnostics;
  const auto loaded = pathcast::fuzz::load("parse_scene", text,
                                           [&] { return io::parse_scene(text, "fuzz.yaml", diagnostics); });
  if (!loaded) return 0;
  const sc::SceneDescription& description = *loaded;
  check_description(description);
  io::Diagnostics again;
  PATHCAST_FUZZ_CHECK(same(description, io::parse_scene(text, "fuzz.yaml", again)),
                      "the same text read twice gave two scenes");
  if (!cheap_to_build(description)) return 0;

  sc::SceneGeometry geometry;
  if (!pathcast::fuzz::accepts(
          "build_geometry", [&] { geometry = sc::build_geometry(description); }, text))
    return 0;
  check_geometry(geometry);
  try {
    render_frames(description, geometry);
  } catch (const std::exception& e) {
    pathcast::fuzz::finding(std::string("an accepted scene fails to render: ") + e.what());
  }
  return 0;
}
