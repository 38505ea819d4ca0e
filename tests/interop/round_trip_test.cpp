// export → import reproduces every sampled pose (within 1e-6: glTF stores
// 32-bit floats), and the exported glTF is structurally what viewers expect.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "interop/exporter.h"
#include "interop/gltf_document.h"
#include "interop_test_util.h"

namespace pathcast::testing {
namespace {

// An uneven, turning, zooming path, with a start time off the frame grid of 0.
constexpr const char* kPath = R"(camera-path: 1
fps: 24
keys:
  - t: 0.25
    position: [0, 1.6, 6]
    look_at: [0, 1, 0]
    fov_deg: 50
  - t: 1.0
    position: [3.5, 2, 2]
    look_at: [0, 0.5, 0]
    fov_deg: 42
  - t: 2.25
    position: [-2, 2.5, -3]
    look_at: [0, 1, 0]
    roll_deg: 15
  - t: 3
    position: [-4, 1.2, 1]
    look_at: [1, 1, 0]
)";

path::PathSpec original() {
  io::Diagnostics d;
  return io::parse_camera_path(kPath, "roundtrip.yaml", d);
}

void expect_same_frames(const path::CameraPath& a, const path::CameraPath& b, double tol,
                        const std::string& what) {
  ASSERT_EQ(a.frame_count(), b.frame_count()) << what;
  double worst_p = 0, worst_q = 0, worst_t = 0, worst_f = 0;
  for (int k = 0; k < a.frame_count(); ++k) {
    const path::Pose p = a.pose_at(a.frame_time(k)), q = b.pose_at(b.frame_time(k));
    worst_t = std::max(worst_t, std::abs(a.frame_time(k) - b.frame_time(k)));
    worst_p = std::max(worst_p, glm::length(p.position - q.position));
    worst_q = std::max(worst_q, angle_between(p.orientation, q.orientation));
    worst_f = std::max(worst_f, std::abs(p.fov_deg - q.fov_deg));
  }
  EXPECT_LT(worst_t, 1e-9) << what;
  EXPECT_LT(worst_p, tol) << what;
  EXPECT_LT(worst_q, tol) << what;
  EXPECT_LT(worst_f, tol * 100) << what;  // degrees
}

std::string write_bytes(const std::string& name, const std::string& bytes) {
  const std::string dir = scratch("roundtrip");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/" + name, std::ios::binary) << bytes;
  return dir + "/" + name;
}

TEST(RoundTrip, GltfExportImportReproducesEverySampledPose) {
  for (const auto& [o, p] : {std::pair{path::OrientationMethod::Squad, path::PositionMethod::Bezier},
                             std::pair{path::OrientationMethod::Slerp, path::PositionMethod::Linear}}) {
    const path::CameraPath camera(original(), o, p);
    for (bool glb : {false, true}) {
      bool fov_varies = false;
      const std::string file =
          write_bytes(glb ? "rt.glb" : "rt.gltf",
                      interop::export_gltf(interop::bake(camera), camera.fps(), {}, glb, fov_varies));
      EXPECT_TRUE(fov_varies);
      const auto back = import_and_load(file);
      EXPECT_EQ(back.spec.fps, 24);  // from the asset's extras
      const path::CameraPath imported(back.spec);
      expect_same_frames(camera, imported, 1e-6, file);
    }
  }
}

TEST(RoundTrip, NerfstudioExportImportReproducesEverySampledPose) {
  const path::CameraPath camera(original());
  for (interop::UpAxis up : {interop::UpAxis::Y, interop::UpAxis::Z}) {
    interop::ExportSettings s;
    s.up = up;
    const std::string file =
        write_bytes("rt.json", interop::export_nerfstudio(interop::bake(camera), camera, s));
    interop::ImportOptions o;
    o.up = up;
    const auto back = import_and_load(file, o);
    const path::CameraPath imported(back.spec);
    expect_same_frames(camera, imported, 1e-12, "nerfstudio");
    // fov too: nerfstudio stores it per frame.
    for (int k = 0; k < camera.frame_count(); ++k)
      EXPECT_NEAR(camera.pose_at(camera.frame_time(k)).fov_deg,
                  imported.pose_at(imported.frame_time(k)).fov_deg, 1e-12);
    // The keyframes keep the keys' times through the transition overrides.
    o.nerfstudio_keyframes = true;
    const auto keys = import_and_load(file, o);
    ASSERT_EQ(keys.spec.keys.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i)
      EXPECT_NEAR(keys.spec.keys[i].t, camera.spec().keys[i].t - 0.25, 1e-12);
  }
}

TEST(RoundTrip, LoopsKeepTheirSeam) {
  io::Diagnostics d;
  const auto spec = io::parse_camera_path(R"(camera-path: 1
fps: 10
loop: true
duration: 2
keys:
  - {t: 0, position: [4, 1, 0], look_at: [0, 1, 0]}
  - {t: 0.7, position: [0, 1, 4], look_at: [0, 1, 0]}
  - {t: 1.3, position: [-4, 1, 0], look_at: [0, 1, 0]}
)",
                                          "loop.yaml", d);
  const path::CameraPath camera(spec);
  const std::string file =
      write_bytes("loop.json", interop::export_nerfstudio(interop::bake(camera), camera, {}));
  const auto back = import_and_load(file);
  EXPECT_TRUE(back.spec.loop);
  EXPECT_EQ(back.spec.duration, 2.0);
  expect_same_frames(camera, path::CameraPath(back.spec), 1e-12, "loop");
}

TEST(GltfExport, StructureIsWhatViewersRead) {
  const path::CameraPath camera(original());
  const auto frames = interop::bake(camera);
  bool fov_varies = false;
  const std::string text = interop::export_gltf(frames, camera.fps(), {}, false, fov_varies);
  const auto j = nlohmann::json::parse(text);
  const std::size_t n = frames.size();
  ASSERT_EQ(n, 67u);  // 0.25 .. 3 s at 24 fps: floor(2.75·24) + 1
  EXPECT_EQ(j["asset"]["version"], "2.0");
  ASSERT_EQ(j["accessors"].size(), 4u);  // times, translation, rotation, yfov (the fov changes)
  EXPECT_EQ(j["extensionsUsed"][0], "KHR_animation_pointer");
  EXPECT_EQ(j["animations"][0]["channels"][2]["target"]["extensions"]["KHR_animation_pointer"]["pointer"],
            "/cameras/0/perspective/yfov");
  EXPECT_EQ(j["accessors"][3]["count"], n);
  EXPECT_EQ(j["bufferViews"][3]["byteLength"], n * 4);
  const char* types[] = {"SCALAR", "VEC3", "VEC4"};
  const std::size_t sizes[] = {4, 12, 16};
  std::size_t total = 0;
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(j["accessors"][a]["count"], n);
    EXPECT_EQ(j["accessors"][a]["type"], types[a]);
    EXPECT_EQ(j["accessors"][a]["componentType"], 5126);
    EXPECT_EQ(j["bufferViews"][a]["byteLength"], n * sizes[a]);
    EXPECT_EQ(j["bufferViews"][a]["byteOffset"], total);
    total += n * sizes[a];
  }
  EXPECT_EQ(j["buffers"][0]["byteLength"], total + n * 4);
  EXPECT_EQ(j["accessors"][0]["min"][0].get<double>(), static_cast<float>(0.25));
  EXPECT_EQ(j["accessors"][0]["max"][0].get<double>(), static_cast<float>(frames.back().t));
  EXPECT_EQ(j["animations"][0]["samplers"][0]["interpolation"], "LINEAR");
  EXPECT_EQ(j["animations"][0]["channels"][1]["target"]["path"], "rotation");
  EXPECT_EQ(j["nodes"][0]["camera"], 0);
  EXPECT_NEAR(j["cameras"][0]["perspective"]["yfov"].get<double>(), 50 * M_PI / 180, 1e-15);
  // The embedded buffer decodes to exactly byteLength bytes holding the times.
  std::string bytes;
  const std::string uri = j["buffers"][0]["uri"];
  ASSERT_TRUE(interop::decode_base64(uri.substr(uri.find(',') + 1), bytes));
  ASSERT_EQ(bytes.size(), total + n * 4);
  float t1;
  std::memcpy(&t1, bytes.data() + 4, 4);
  EXPECT_EQ(t1, static_cast<float>(0.25 + 1.0 / 24));
  // The GLB holds the same JSON in a 4-byte aligned container.
  const std::string glb = interop::export_gltf(frames, camera.fps(), {}, true, fov_varies);
  EXPECT_EQ(glb.compare(0, 4, "glTF"), 0);
  EXPECT_EQ(glb.size() % 4, 0u);
}

}  // namespace
}  // namespace pathcast::testing
