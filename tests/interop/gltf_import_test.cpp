// glTF camera animations written by the test itself, imported through the
// whole chain (import, YAML, loader) and compared with glTF's own semantics
// evaluated independently here.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <glm/gtc/quaternion.hpp>
#include <numbers>

#include "gltf_builder.h"
#include "interop_test_util.h"

namespace pathcast::testing {
namespace {

using Storage = GltfBuilder::Storage;
constexpr double kPi = std::numbers::pi;

// x, y, z, w of a rotation by `deg` about a unit axis.
std::vector<double> xyzw(const glm::dvec3& axis, double deg) {
  const double h = deg * kPi / 360.0;
  return {axis.x * std::sin(h), axis.y * std::sin(h), axis.z * std::sin(h), std::cos(h)};
}
glm::dquat quat(const std::vector<double>& v, std::size_t at = 0) {
  return glm::normalize(glm::dquat(v[at + 3], v[at], v[at + 1], v[at + 2]));
}
std::vector<double> cat(std::initializer_list<std::vector<double>> parts) {
  std::vector<double> out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

TEST(GltfImport, LinearSamplersBecomeSlerpAndLinearThroughTheSameValues) {
  GltfBuilder b;
  const int cam = b.add_node({{"name", "Camera"}, {"camera", b.add_camera(0.7, "lens")}});
  b.animate(cam, "translation", "LINEAR", {0, 1, 2.5}, {0, 1, 5, 2, 1, 4, -1, 3, 0});
  const auto r0 = xyzw({0, 1, 0}, 0), r1 = xyzw({0, 1, 0}, 90), r2 = xyzw({1, 0, 0}, 60);
  b.animate(cam, "rotation", "LINEAR", {0, 1, 2.5}, cat({r0, r1, r2}));
  const auto loaded = import_and_load(b.write(scratch("gltf_linear"), "linear", Storage::ExternalBin));
  const auto& spec = loaded.spec;
  EXPECT_EQ(spec.orientation, path::OrientationMethod::Slerp);
  EXPECT_EQ(spec.position, path::PositionMethod::Linear);
  ASSERT_EQ(spec.keys.size(), 3u);
  EXPECT_EQ(spec.keys[2].t, 2.5);
  EXPECT_NEAR(spec.keys[0].fov_deg, 0.7 * 180 / kPi, 1e-12);
  expect_near(spec.keys[1].position, {2, 1, 4}, 1e-6);
  EXPECT_LT(angle_between(spec.keys[2].orientation, quat(r2)), 1e-6);
  // Between keys: glTF's lerp and shortest-arc slerp.
  const path::CameraPath camera(spec);
  const path::Pose mid = camera.pose_at(0.5);
  expect_near(mid.position, {1, 1, 4.5}, 1e-6);
  EXPECT_LT(angle_between(mid.orientation, quat(xyzw({0, 1, 0}, 45))), 1e-6);
  const path::Pose later = camera.pose_at(1.75);
  const glm::dquat expected = glm::slerp(quat(r1), quat(r2), 0.5);
  EXPECT_LT(angle_between(later.orientation, expected), 1e-6);
  // The file explains itself.
  EXPECT_NE(loaded.yaml.find("# Camera: node 0 'Camera', camera 0 'lens'"), std::string::npos) << loaded.yaml;
  EXPECT_NE(loaded.yaml.find("LINEAR"), std::string::npos);
  EXPECT_NE(loaded.yaml.find("orientation slerp"), std::string::npos);
}

TEST(GltfImport, StepHoldsEachValueUntilTheNextKey) {
  GltfBuilder b;
  const int cam = b.add_node({{"camera", b.add_camera(0.8)}});
  b.animate(cam, "translation", "STEP", {0, 1, 2}, {0, 0, 0, 4, 0, 0, 4, 2, 0});
  const auto r = cat({xyzw({0, 1, 0}, 0), xyzw({0, 1, 0}, 30), xyzw({0, 1, 0}, 80)});
  b.animate(cam, "rotation", "STEP", {0, 1, 2}, r);
  const auto loaded = import_and_load(b.write(scratch("gltf_step"), "step", Storage::DataUri));
  ASSERT_EQ(loaded.spec.keys.size(), 5u);  // 0, 1−ε, 1, 2−ε, 2
  const path::CameraPath camera(loaded.spec);
  for (double t : {0.0, 0.5, 0.999}) {
    expect_near(camera.pose_at(t).position, {0, 0, 0}, 1e-12, "t=" + std::to_string(t));
    EXPECT_LT(angle_between(camera.pose_at(t).orientation, quat(r, 0)), 1e-7);
  }
  for (double t : {1.0, 1.5, 1.999}) {
    expect_near(camera.pose_at(t).position, {4, 0, 0}, 1e-12, "t=" + std::to_string(t));
    EXPECT_LT(angle_between(camera.pose_at(t).orientation, quat(r, 4)), 1e-7);
  }
  expect_near(camera.pose_at(2.0).position, {4, 2, 0}, 1e-12);
  // Every frame at 30 fps shows the held value of its time.
  for (int k = 0; k < camera.frame_count(); ++k) {
    const double t = camera.frame_time(k);
    const glm::dvec3 want = t < 1 ? glm::dvec3(0) : t < 2 ? glm::dvec3(4, 0, 0) : glm::dvec3(4, 2, 0);
    expect_near(camera.pose_at(t).position, want, 1e-9, "frame " + std::to_string(k));
  }
  EXPECT_NE(loaded.yaml.find("STEP holds"), std::string::npos);
}

// glTF's cubic Hermite (Appendix C), written out here independently.
glm::dvec3 hermite(const std::vector<double>& times, const std::vector<double>& v, double t) {
  std::size_t i = 0;
  while (i + 2 < times.size() && t > times[i + 1]) ++i;
  const double d = times[i + 1] - times[i], s = (t - times[i]) / d;
  auto at = [&](std::size_t key, int slot) {
    return glm::dvec3(v[key * 9 + slot * 3], v[key * 9 + slot * 3 + 1], v[key * 9 + slot * 3 + 2]);
  };
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * at(i, 1) + (s3 - 2 * s2 + s) * d * at(i, 2) +
         (-2 * s3 + 3 * s2) * at(i + 1, 1) + (s3 - s2) * d * at(i + 1, 0);
}

TEST(GltfImport, CubicSplineTranslationIsTheSameCubicAsBezierHandles) {
  GltfBuilder b;
  const int cam = b.add_node({{"camera", b.add_camera(0.9)}});
  const std::vector<double> times{0, 1, 3};
  // in-tangent, value, out-tangent per key (dyadic numbers: exact in float).
  const std::vector<double> v{0,  0,   0, 0, 0,  0,   1,    2,  0,  //
                              -1, 0.5, 2, 2, 1,  -1,  0.25, -1, 3,  //
                              1,  1,   1, 4, -2, 0.5, 0,    0,  0};
  b.animate(cam, "translation", "CUBICSPLINE", times, v);
  // A rotation with other key times: the cubic is split at t = 2 exactly.
  b.animate(cam, "rotation", "LINEAR", {0, 2}, cat({xyzw({0, 1, 0}, 0), xyzw({0, 1, 0}, 50)}));
  const auto loaded = import_and_load(b.write(scratch("gltf_cubic"), "cubic", Storage::Glb));
  const auto& spec = loaded.spec;
  EXPECT_EQ(spec.position, path::PositionMethod::Bezier);
  ASSERT_EQ(spec.keys.size(), 4u);
  EXPECT_TRUE(spec.keys[0].handles.out && spec.keys[3].handles.in);
  const path::CameraPath camera(spec);
  double worst = 0;
  for (int k = 0; k <= 300; ++k) {
    const double t = 3.0 * k / 300;
    worst = std::max(worst, glm::length(camera.pose_at(t).position - hermite(times, v, t)));
  }
  EXPECT_LT(worst, 1e-12);
  // Rotation held after its last key (glTF clamps), reached at t = 2.
  EXPECT_LT(angle_between(camera.pose_at(2.5).orientation, quat(xyzw({0, 1, 0}, 50))), 1e-7);
  EXPECT_NE(loaded.yaml.find("handles: {"), std::string::npos);
}

TEST(GltfImport, CubicSplineRotationBecomesSquadThroughEveryKey) {
  GltfBuilder b;
  const int cam = b.add_node({{"camera", b.add_camera(0.9)}});
  std::vector<double> v;
  const std::vector<std::vector<double>> keys{xyzw({0, 1, 0}, 0), xyzw({0, 1, 0}, 40), xyzw({1, 0, 0}, 30)};
  for (const auto& k : keys) v = cat({v, {0, 0, 0, 0}, k, {0, 0, 0, 0}});
  b.animate(cam, "rotation", "CUBICSPLINE", {0, 1, 2}, v);
  const auto loaded = import_and_load(b.write(scratch("gltf_cubic_rot"), "cubicrot", Storage::DataUri));
  EXPECT_EQ(loaded.spec.orientation, path::OrientationMethod::Squad);
  ASSERT_EQ(loaded.spec.keys.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_LT(angle_between(loaded.spec.keys[i].orientation, quat(keys[i])), 1e-7);
  EXPECT_NE(loaded.yaml.find("orientation squad"), std::string::npos);
}

TEST(GltfImport, StaticParentsTransformTheAnimatedCamera) {
  GltfBuilder b;
  const auto parent_rot = xyzw({0, 1, 0}, 90);
  const int rig = b.add_node(
      {{"name", "rig"}, {"translation", {1, 2, 3}}, {"rotation", parent_rot}, {"scale", {2, 2, 2}}});
  const int root = b.add_node({{"name", "root"}, {"translation", {0, 10, 0}}});
  const int cam = b.add_node({{"camera", b.add_camera(0.5)}});
  b.add_child(root, rig);
  b.add_child(rig, cam);
  b.animate(cam, "translation", "LINEAR", {0, 2}, {0, 0, 0, 1, 0, 0});
  b.animate(cam, "rotation", "LINEAR", {0, 2}, cat({xyzw({1, 0, 0}, 0), xyzw({1, 0, 0}, 40)}));
  const auto loaded = import_and_load(b.write(scratch("gltf_nested"), "nested", Storage::ExternalBin));
  const path::CameraPath camera(loaded.spec);
  const glm::dquat pr = quat(parent_rot);
  for (double t : {0.0, 0.5, 1.0, 2.0}) {
    const glm::dvec3 local(t / 2, 0, 0);
    const glm::dvec3 want = glm::dvec3(0, 10, 0) + glm::dvec3(1, 2, 3) + pr * (2.0 * local);
    const path::Pose p = camera.pose_at(t);
    expect_near(p.position, want, 1e-6, "t=" + std::to_string(t));
    EXPECT_LT(angle_between(p.orientation, pr * quat(xyzw({1, 0, 0}, 20 * t))), 1e-6) << t;
  }
  EXPECT_NE(loaded.yaml.find("Parents (their transforms are applied): node 0 'rig' <- node 1 'root'"),
            std::string::npos)
      << loaded.yaml;
}

TEST(GltfImport, AnimatedParentsGiveTheWorldPoseAtEveryKeyTime) {
  GltfBuilder b;
  const int rig = b.add_node({{"name", "turntable"}});
  const int cam = b.add_node({{"camera", b.add_camera(0.5)}});
  b.add_child(rig, cam);
  b.animate(rig, "rotation", "LINEAR", {0, 2}, cat({xyzw({0, 1, 0}, 0), xyzw({0, 1, 0}, 120)}));
  b.animate(cam, "translation", "LINEAR", {0, 1, 2}, {0, 0, 5, 0, 1, 5, 0, 0, 5});
  const auto loaded = import_and_load(b.write(scratch("gltf_parent_anim"), "parent", Storage::DataUri));
  ASSERT_EQ(loaded.spec.keys.size(), 3u);
  const double heights[] = {0, 1, 0};
  for (int i = 0; i < 3; ++i) {
    const glm::dquat r = quat(xyzw({0, 1, 0}, 60.0 * i));
    expect_near(loaded.spec.keys[i].position, r * glm::dvec3(0, heights[i], 5), 1e-6);
    EXPECT_LT(angle_between(loaded.spec.keys[i].orientation, r), 1e-6);
  }
  EXPECT_NE(loaded.yaml.find("at every key time, not"), std::string::npos);
}

TEST(GltfImport, StoragesReadTheSameBytes) {
  GltfBuilder b;
  const int cam = b.add_node({{"camera", b.add_camera(0.6)}});
  b.animate(cam, "translation", "LINEAR", {0, 0.5, 1}, {0.1, 0.2, 0.3, 1, 2, 3, -4, 5, 6});
  std::vector<std::string> yamls;
  for (Storage s : {Storage::ExternalBin, Storage::DataUri, Storage::Glb}) {
    auto loaded = import_and_load(b.write(scratch("gltf_storage"), "s" + std::to_string(int(s)), s));
    const auto body = loaded.yaml.find("camera-path: 1");
    yamls.push_back(loaded.yaml.substr(body));
  }
  EXPECT_EQ(yamls[0], yamls[1]);
  EXPECT_EQ(yamls[0], yamls[2]);
}

TEST(GltfImport, UpZTurnsAZUpWorldIntoYUp) {
  GltfBuilder b;
  // An upright camera in a Z-up world looking along +Y: rotated 90° about X.
  const int cam = b.add_node({{"camera", b.add_camera(0.6)}, {"rotation", xyzw({1, 0, 0}, 90)}});
  b.animate(cam, "translation", "LINEAR", {0, 1}, {1, 2, 3, 1, 4, 3});
  interop::ImportOptions o;
  o.up = interop::UpAxis::Z;
  const auto loaded = import_and_load(b.write(scratch("gltf_upz"), "upz", Storage::DataUri), o);
  expect_near(loaded.spec.keys[0].position, {1, 3, -2}, 1e-6);
  expect_near(loaded.spec.keys[1].position, {1, 3, -4}, 1e-6);
  // Upright and looking down pathcast's −Z: the identity.
  EXPECT_LT(angle_between(loaded.spec.keys[0].orientation, glm::dquat(1, 0, 0, 0)), 1e-6);
  EXPECT_NE(loaded.yaml.find("--up z"), std::string::npos);
  // Without --up z the same file keeps glTF's Y-up frame.
  const auto plain = import_and_load(b.write(scratch("gltf_upz"), "upz", Storage::DataUri));
  expect_near(plain.spec.keys[0].position, {1, 2, 3}, 1e-6);
}

TEST(GltfImport, CameraByNameOrIndex) {
  GltfBuilder b;
  const int a = b.add_node({{"name", "A"}, {"camera", b.add_camera(0.5, "lensA")}});
  const int c = b.add_node({{"name", "B"}, {"camera", b.add_camera(1.0, "lensB")}});
  b.animate(a, "translation", "LINEAR", {0, 1}, {0, 0, 0, 1, 0, 0});
  b.animate(c, "translation", "LINEAR", {0, 1}, {0, 0, 0, 0, 7, 0});
  const std::string file = b.write(scratch("gltf_choose"), "two", Storage::DataUri);
  auto y_of = [&](const std::string& name) {
    interop::ImportOptions o;
    o.camera = name;
    return import_and_load(file, o).spec.keys[1].position.y;
  };
  EXPECT_NEAR(y_of(""), 0, 1e-9);
  EXPECT_NEAR(y_of("B"), 7, 1e-6);
  EXPECT_NEAR(y_of("1"), 7, 1e-6);
  EXPECT_NEAR(y_of("lensB"), 7, 1e-6);
  EXPECT_NEAR(y_of("A"), 0, 1e-9);
  interop::ImportOptions o;
  o.camera = "C";
  const Error e = import_error(file, o);
  EXPECT_EQ(e.code(), ExitCode::Usage);
  EXPECT_NE(e.message().find("0 (node 0 'A'), 1 (node 1 'B')"), std::string::npos) << e.message();
}

// A valid asset to break in the error tests.
GltfBuilder valid_asset() {
  GltfBuilder b;
  const int cam = b.add_node({{"camera", b.add_camera(0.6)}});
  b.animate(cam, "translation", "LINEAR", {0, 1}, {0, 0, 0, 1, 0, 0});
  b.animate(cam, "rotation", "LINEAR", {0, 1}, cat({xyzw({0, 1, 0}, 0), xyzw({0, 1, 0}, 10)}));
  return b;
}

TEST(GltfImportErrors, NameTheFileAndTheJsonPointer) {
  struct Case {
    std::string name;
    std::function<void(nlohmann::json&)> breakit;
    std::string message;
  };
  const std::vector<Case> cases{
      {"interp", [](nlohmann::json& j) { j["animations"][0]["samplers"][1]["interpolation"] = "QUADRATIC"; },
       "/animations/0/samplers/1/interpolation: expected \"STEP\", \"LINEAR\" or \"CUBICSPLINE\", found "
       "\"QUADRATIC\""},
      {"accessor", [](nlohmann::json& j) { j["accessors"][1]["count"] = 3; },
       "/accessors/1: 3 VEC3 elements from byte 0 do not fit in bufferView of 24 bytes"},
      {"yfov", [](nlohmann::json& j) { j["cameras"][0]["perspective"]["yfov"] = 4; },
       "/cameras/0/perspective/yfov: expected a vertical field of view in radians, 0 < yfov < π, found 4"},
      {"ortho", [](nlohmann::json& j) { j["cameras"][0]["type"] = "orthographic"; },
       "/cameras/0/type: expected \"perspective\""},
      {"node", [](nlohmann::json& j) { j["animations"][0]["channels"][0]["target"]["node"] = 9; },
       "/animations/0/channels/0/target/node: expected an index into 'nodes' (0 to 0), found 9"},
      {"times",
       [](nlohmann::json& j) {
         j["accessors"][0]["bufferView"] = 1;
         j["accessors"][0]["count"] = 2;
       },
       "/animations/0/samplers/0/input: key times must increase strictly"},
      {"version", [](nlohmann::json& j) { j["asset"]["version"] = "1.0"; },
       "/asset/version: expected glTF version"},
      {"nocam", [](nlohmann::json& j) { j["nodes"][0].erase("camera"); },
       "no camera: expected a node with a 'camera'"},
      {"noanim", [](nlohmann::json& j) { j.erase("animations"); }, "is not animated"},
      {"buflen", [](nlohmann::json& j) { j["buffers"][0]["byteLength"] = 1000; },
       "/buffers/0/byteLength: says 1000 bytes"},
  };
  for (const Case& c : cases) {
    const std::string file =
        valid_asset().write(scratch("gltf_errors"), c.name, GltfBuilder::Storage::DataUri);
    nlohmann::json j;
    std::ifstream(file) >> j;
    c.breakit(j);
    std::ofstream(file) << j.dump();
    const Error e = import_error(file);
    EXPECT_EQ(e.code(), ExitCode::DataError) << c.name;
    EXPECT_EQ(e.where().file, file) << c.name;
    EXPECT_NE(e.message().find(c.message), std::string::npos) << c.name << ": " << e.message();
  }
}

TEST(GltfImportErrors, SyntaxErrorsHaveLineAndColumnAndMissingFilesAre66) {
  const std::string dir = scratch("gltf_syntax");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/bad.gltf") << "{\n  \"asset\": {\"version\": \"2.0\"},\n  \"nodes\": [1, 2,, 3]\n}\n";
  const Error e = import_error(dir + "/bad.gltf");
  EXPECT_EQ(e.code(), ExitCode::DataError);
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().column, 18);  // the second ','
  EXPECT_EQ(import_error(dir + "/none.gltf").code(), ExitCode::NoInput);
  // A missing external buffer is a missing input too, named.
  const std::string file = valid_asset().write(dir, "ext", GltfBuilder::Storage::ExternalBin);
  std::filesystem::remove(dir + "/ext.bin");
  const Error b = import_error(file);
  EXPECT_EQ(b.code(), ExitCode::NoInput);
  EXPECT_EQ(b.where().file, dir + "/ext.bin");
  // A truncated .glb.
  const std::string glb = valid_asset().write(dir, "cut", GltfBuilder::Storage::Glb);
  std::filesystem::resize_file(glb, 30);
  const Error g = import_error(glb);
  EXPECT_EQ(g.code(), ExitCode::DataError);
  EXPECT_NE(g.message().find("GLB"), std::string::npos) << g.message();
}

}  // namespace
}  // namespace pathcast::testing
