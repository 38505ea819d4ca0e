// nerfstudio camera paths written by the test: the dense camera_path and the
// keyframes, transition times, loops, orthonormalisation, signs, Z-up.
#include <gtest/gtest.h>

#include <fstream>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "interop/conventions.h"
#include "interop_test_util.h"

namespace pathcast::testing {
namespace {

// Row-major camera-to-world of (R, p), optionally with R scaled/sheared by `m`.
std::vector<double> c2w(const glm::dquat& q, const glm::dvec3& p, const glm::dmat3& m = glm::dmat3(1.0)) {
  const glm::dmat3 r = glm::mat3_cast(q) * m;
  std::vector<double> out;
  for (int row = 0; row < 3; ++row) {
    for (int c = 0; c < 3; ++c) out.push_back(r[c][row]);
    out.push_back(p[row]);
  }
  out.insert(out.end(), {0, 0, 0, 1});
  return out;
}

std::string write(const std::string& name, const nlohmann::json& j) {
  const std::string dir = scratch("nerfstudio");
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/" + name + ".json";
  std::ofstream(file) << j.dump(2);
  return file;
}

glm::dquat about(const glm::dvec3& axis, double deg) { return glm::angleAxis(glm::radians(deg), axis); }

TEST(NerfstudioImport, DenseCameraPathFramesAreTheKeysAtKOverFps) {
  nlohmann::json j = {
      {"fps", 24}, {"seconds", 0.125}, {"is_cycle", false}, {"camera_path", nlohmann::json::array()}};
  std::vector<glm::dquat> qs;
  for (int k = 0; k < 3; ++k) {
    qs.push_back(about({0, 1, 0}, 10.0 * k));
    j["camera_path"].push_back(
        {{"camera_to_world", c2w(qs.back(), {double(k), 1, 2})}, {"fov", 40 + k}, {"aspect", 1.5}});
  }
  const auto loaded = import_and_load(write("dense", j));
  ASSERT_EQ(loaded.spec.keys.size(), 3u);
  EXPECT_EQ(loaded.spec.fps, 24);
  EXPECT_EQ(loaded.spec.keys[2].t, 2.0 / 24);
  const path::CameraPath camera(loaded.spec);
  ASSERT_EQ(camera.frame_count(), 3);
  for (int k = 0; k < 3; ++k) {
    const path::Pose p = camera.pose_at(camera.frame_time(k));
    expect_near(p.position, {double(k), 1, 2}, 1e-12);
    EXPECT_LT(angle_between(p.orientation, qs[k]), 1e-12);
    EXPECT_NEAR(p.fov_deg, 40 + k, 1e-12);
  }
}

TEST(NerfstudioImport, KeyframeTimesComeFromTransitions) {
  nlohmann::json j = {{"fps", 30},
                      {"default_fov", 50},
                      {"default_transition_sec", 2.0},
                      {"keyframes", nlohmann::json::array()}};
  for (int k = 0; k < 3; ++k)
    j["keyframes"].push_back(
        {{"matrix", c2w(about({0, 1, 0}, 20.0 * k), {0, 0, double(k)})},
         {"fov", 45},
         {"override_transition_enabled", k == 2},
         {"override_transition_sec", k == 2 ? nlohmann::json(0.5) : nlohmann::json(nullptr)}});
  interop::ImportOptions o;
  o.nerfstudio_keyframes = true;
  const auto loaded = import_and_load(write("keys", j), o);
  ASSERT_EQ(loaded.spec.keys.size(), 3u);
  EXPECT_EQ(loaded.spec.keys[1].t, 2.0);
  EXPECT_EQ(loaded.spec.keys[2].t, 2.5);  // the override is the transition into key 2
  EXPECT_EQ(loaded.spec.orientation, path::OrientationMethod::Squad);
  // A cycle closes with key 0's transition.
  j["is_cycle"] = true;
  j["keyframes"][0]["override_transition_enabled"] = true;
  j["keyframes"][0]["override_transition_sec"] = 1.5;
  const auto cycle = import_and_load(write("keys_cycle", j), o);
  EXPECT_TRUE(cycle.spec.loop);
  EXPECT_EQ(cycle.spec.duration, 4.0);
}

TEST(NerfstudioImport, OlderKeyframesSpreadEvenlyOverSeconds) {
  nlohmann::json j = {{"seconds", 6}, {"keyframes", nlohmann::json::array()}};
  for (int k = 0; k < 4; ++k)
    j["keyframes"].push_back({{"matrix", c2w(about({0, 1, 0}, 5.0 * k), {double(k), 0, 0})}, {"fov", 50}});
  const auto open = import_and_load(write("even", j));
  EXPECT_EQ(open.spec.keys[3].t, 6.0);
  EXPECT_EQ(open.spec.keys[1].t, 2.0);
  j["is_cycle"] = true;
  const auto loop = import_and_load(write("even_cycle", j));
  EXPECT_EQ(loop.spec.keys[1].t, 1.5);
  EXPECT_EQ(loop.spec.duration, 6.0);
}

TEST(NerfstudioImport, MatricesAreOrthonormalisedByPolarDecomposition) {
  // A rotation times a symmetric positive stretch: the polar factor is the
  // rotation exactly, whatever the stretch (Gram–Schmidt would tilt it).
  const glm::dquat q = about(glm::normalize(glm::dvec3(1, 2, 3)), 70);
  const glm::dmat3 stretch(1.3, 0.2, 0.1, 0.2, 0.9, -0.05, 0.1, -0.05, 1.1);  // symmetric, positive definite
  nlohmann::json j = {{"fps", 30}, {"camera_path", nlohmann::json::array()}};
  j["camera_path"].push_back({{"camera_to_world", c2w(q, {0, 0, 0}, stretch)}, {"fov", 50}});
  j["camera_path"].push_back({{"camera_to_world", c2w(q, {1, 0, 0})}, {"fov", 50}});
  const auto loaded = import_and_load(write("stretch", j));
  EXPECT_LT(angle_between(loaded.spec.keys[0].orientation, q), 1e-12);
  EXPECT_NE(loaded.yaml.find("1 matrices were not orthonormal"), std::string::npos) << loaded.yaml;
  // A mirror has no close rotation.
  j["camera_path"][0]["camera_to_world"] = c2w(q, {0, 0, 0}, glm::dmat3(-1, 0, 0, 0, 1, 0, 0, 0, 1));
  const Error e = import_error(write("mirror", j));
  EXPECT_EQ(e.code(), ExitCode::DataError);
  EXPECT_NE(e.message().find("/camera_path/0/camera_to_world: the matrix's 3x3 part is singular or mirrored"),
            std::string::npos)
      << e.message();
}

TEST(NerfstudioImport, SignsAreCanonicalised) {
  // Quaternions from matrices come with w >= 0 where w is largest; a turn
  // past 180° must still continue in one hemisphere.
  nlohmann::json j = {{"fps", 10}, {"camera_path", nlohmann::json::array()}};
  for (int k = 0; k < 5; ++k)
    j["camera_path"].push_back(
        {{"camera_to_world", c2w(about({0, 1, 0}, 80.0 * k), {0, 0, 0})}, {"fov", 50}});
  const auto loaded = import_and_load(write("signs", j));
  const auto& keys = loaded.spec.keys;
  EXPECT_GE(keys[0].orientation.w, 0);
  for (std::size_t i = 1; i < keys.size(); ++i)
    EXPECT_GT(glm::dot(keys[i].orientation, keys[i - 1].orientation), 0);
}

TEST(NerfstudioImport, UpZTurnsTheWorld) {
  // In a Z-up world, an upright camera looking along +Y.
  const glm::dquat upright = about({1, 0, 0}, 90);
  nlohmann::json j = {{"fps", 30}, {"camera_path", nlohmann::json::array()}};
  j["camera_path"].push_back({{"camera_to_world", c2w(upright, {1, 2, 3})}, {"fov", 50}});
  j["camera_path"].push_back({{"camera_to_world", c2w(upright, {1, 5, 3})}, {"fov", 50}});
  interop::ImportOptions o;
  o.up = interop::UpAxis::Z;
  const auto loaded = import_and_load(write("upz", j), o);
  expect_near(loaded.spec.keys[0].position, {1, 3, -2}, 1e-12);
  expect_near(loaded.spec.keys[1].position, {1, 3, -5}, 1e-12);
  EXPECT_LT(angle_between(loaded.spec.keys[0].orientation, glm::dquat(1, 0, 0, 0)), 1e-12);
}

TEST(NerfstudioImportErrors, PointAtTheValue) {
  nlohmann::json j = {{"fps", 30},
                      {"camera_path", {{{"camera_to_world", std::vector<double>(15, 0.0)}, {"fov", 50}}}}};
  Error e = import_error(write("short", j));
  EXPECT_EQ(e.code(), ExitCode::DataError);
  EXPECT_NE(e.message().find("/camera_path/0/camera_to_world: expected a camera-to-world 4x4 matrix"),
            std::string::npos)
      << e.message();
  j = {{"fps", 30},
       {"camera_path", {{{"camera_to_world", c2w(glm::dquat(1, 0, 0, 0), {0, 0, 0})}, {"fov", 190}}}}};
  e = import_error(write("fov", j));
  EXPECT_NE(e.message().find("/camera_path/0/fov: expected a vertical field of view in degrees"),
            std::string::npos)
      << e.message();
  j = {{"camera_path", {{{"camera_to_world", c2w(glm::dquat(1, 0, 0, 0), {0, 0, 0})}, {"fov", 50}}}}};
  e = import_error(write("nofps", j));
  EXPECT_NE(e.message().find("missing 'fps'"), std::string::npos) << e.message();
  j = {{"something", 1}};
  e = import_error(write("other", j));
  EXPECT_NE(e.message().find("expected a glTF 2.0 asset"), std::string::npos) << e.message();
}

}  // namespace
}  // namespace pathcast::testing
