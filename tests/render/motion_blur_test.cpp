// Camera motion blur (docs/motion.md#shutter-and-motion-blur): a still camera renders the same image with
// or without a shutter; a camera turning about +Y smears a sphere sideways
// by the angle it turns while the shutter is open, and not vertically.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <vector>

#include "render_helpers.h"

namespace pathcast::render {
namespace {

constexpr int kW = 64, kH = 48;
constexpr double kFov = 50.0, kDistance = 6.0, kRadius = 1.0;

EmbreeScene sphere_scene() {
  scene::SceneGeometry g;
  g.spheres.push_back({"ball", {0, 0, -kDistance}, kRadius, {0.9, 0.3, 0.2}});
  return EmbreeScene(g, {}, {});
}

path::Pose turned(double angle) {
  return testing::pose_at({0, 0, 0}, {std::cos(angle / 2), 0, std::sin(angle / 2), 0}, kFov);
}

// Poses at the centres of `parts` equal parts of a shutter over which the
// camera turns from −turn/2 to +turn/2.
std::vector<path::Pose> shutter(double turn, int parts = 256) {
  std::vector<path::Pose> poses;
  for (int b = 0; b < parts; ++b) poses.push_back(turned(((b + 0.5) / parts - 0.5) * turn));
  return poses;
}

// A path with a key at each whole second through `positions`, at `fps`.
path::PathSpec key_per_second(double fps, std::initializer_list<glm::dvec3> positions) {
  path::PathSpec s;
  s.fps = fps;
  for (const glm::dvec3& p : positions) {
    path::Keyframe key;
    key.t = static_cast<double>(s.keys.size());
    key.position = p;
    s.keys.push_back(key);
  }
  return s;
}

float coverage(const Film& f, int x, int y) { return f.rgba[4 * f.index(x, y) + 3]; }

// Pixels of a row (or column) that the sphere covers only part of the time.
int partial(const Film& f, bool row) {
  int count = 0;
  for (int i = 0; i < (row ? kW : kH); ++i) {
    const float a = row ? coverage(f, i, kH / 2) : coverage(f, kW / 2, i);
    count += a > 0.05f && a < 0.95f;
  }
  return count;
}

}  // namespace

TEST(MotionBlur, StillCameraGivesTheSameImageAsNoBlur) {
  const EmbreeScene scene = sphere_scene();
  for (int spp : {1, 4}) {
    const auto settings = testing::settings(kW, kH, scene::Integrator::Shaded, spp, 2);
    Film sharp, blurred;
    render_frame(scene, {turned(0.3), 7}, settings, sharp);
    const std::vector<path::Pose> still(64, turned(0.3));
    render_frame(scene, {turned(0.3), 7, still}, settings, blurred);
    EXPECT_EQ(sharp.rgba, blurred.rgba) << spp;
    EXPECT_EQ(sharp.depth, blurred.depth) << spp;
    EXPECT_EQ(sharp.normal, blurred.normal) << spp;
  }
}

TEST(MotionBlur, TurningCameraSmearsSidewaysByTheAngleTurned) {
  const EmbreeScene scene = sphere_scene();
  const auto settings = testing::settings(kW, kH, scene::Integrator::Albedo, 64);
  // Pixels per radian at the silhouette's edge (angle φ off axis): the
  // image x of a direction is (H/2)·tan φ / tan(fov/2) from the centre.
  const double edge = std::asin(kRadius / kDistance);
  const double per_radian =
      0.5 * kH / std::tan(0.5 * kFov * M_PI / 180.0) / (std::cos(edge) * std::cos(edge));
  Film sharp;
  render_frame(scene, {turned(0.0), 0}, settings, sharp);
  EXPECT_LE(partial(sharp, true), 4);
  for (double turn : {0.08, 0.16}) {  // the angle turned while the shutter is open, rad
    Film blurred;
    render_frame(scene, {turned(0.0), 0, shutter(turn)}, settings, blurred);
    // Each side's coverage ramps linearly over per_radian·turn pixels, 90 %
    // of them strictly between 0.05 and 0.95.
    const double expected = 2.0 * 0.9 * per_radian * turn;
    EXPECT_NEAR(partial(blurred, true), expected, 3.0) << turn;
    // The turn is about +Y: the top and bottom edges stay sharp.
    EXPECT_LE(partial(blurred, false), partial(sharp, false) + 2) << turn;
    // Centred on the frame time: the smear is symmetric about the sharp image.
    double sharp_sum = 0, blurred_sum = 0, sharp_x = 0, blurred_x = 0;
    for (int x = 0; x < kW; ++x) {
      sharp_sum += coverage(sharp, x, kH / 2), blurred_sum += coverage(blurred, x, kH / 2);
      sharp_x += (x + 0.5) * coverage(sharp, x, kH / 2),
          blurred_x += (x + 0.5) * coverage(blurred, x, kH / 2);
    }
    EXPECT_NEAR(blurred_x / blurred_sum, sharp_x / sharp_sum, 0.3) << turn;
    // Z, N, albedo are the frame time's (pixel-centre rays at the shutter's centre).
    EXPECT_EQ(blurred.depth, sharp.depth);
  }
}

// docs/motion.md#shutter-and-motion-blur: the open shutter of frame k is `shutter` of the frame
// interval centred on t_k, cut into equal parts, one pose at each part's centre; a
// loop's times wrap around the seam, an open path's are clamped.
TEST(MotionBlur, ShutterPosesWrapOnALoopAndClampOnAnOpenPath) {
  path::PathSpec s = key_per_second(10.0, {{0, 0, 0}, {2, 0, 0}, {2, 0, 2}});
  s.loop = true;
  s.duration = 3.0;
  s.position = path::PositionMethod::Linear;
  const path::CameraPath loop(s);
  EXPECT_TRUE(shutter_poses(loop, 0, 0.0).empty()) << "a closed shutter has no poses";
  EXPECT_EQ(shutter_poses(loop, 5, 0.5).size(), static_cast<std::size_t>(kShutterParts));
  // Frame 0, half open over 4 parts: centres at ±0.00625 s and ±0.01875 s of t = 0.
  const std::vector<path::Pose> wrapped = shutter_poses(loop, 0, 0.5, 4);
  ASSERT_EQ(wrapped.size(), 4u);
  const double expected[] = {3.0 - 0.01875, 3.0 - 0.00625, 0.00625, 0.01875};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(wrapped[i].t, expected[i], 1e-12) << i;
    EXPECT_EQ(wrapped[i].position, loop.pose_at(wrapped[i].t).position) << i;
  }
  EXPECT_GT(wrapped[0].position.z, 0.0) << "before the seam: on the closing segment";
  // Frame 15 (t = 1.5), fully open: the parts cover [1.45, 1.55].
  const std::vector<path::Pose> inside = shutter_poses(loop, 15, 1.0, 2);
  EXPECT_NEAR(inside[0].t, 1.475, 1e-12);
  EXPECT_NEAR(inside[1].t, 1.525, 1e-12);
  // An open path holds its first pose before t_0.
  s.loop = false;
  const path::CameraPath open(s);
  const std::vector<path::Pose> clamped = shutter_poses(open, 0, 0.5, 4);
  EXPECT_EQ(clamped[0].position, open.pose_at(0.0).position);
  EXPECT_EQ(clamped[1].position, open.pose_at(0.0).position);
  EXPECT_NE(clamped[3].position, open.pose_at(0.0).position);
}

// render::frame_camera takes a frame's pose and its shutter's poses from the path: the
// pose at t_k, and exactly CameraPath::shutter_poses (empty when closed).
TEST(MotionBlur, FrameCameraTakesTheShutterFromThePath) {
  path::PathSpec s = key_per_second(8.0, {{0, 0, 0}, {1, 0, 0}});
  s.keys[1].orientation = turned(0.5).orientation;
  const path::CameraPath camera(s);
  const FrameCamera blurred = frame_camera(camera, 3, 0.5);
  EXPECT_EQ(blurred.frame, 3);
  EXPECT_EQ(blurred.pose.position, camera.pose_at(camera.frame_time(3)).position);
  EXPECT_EQ(blurred.pose.orientation, camera.pose_at(camera.frame_time(3)).orientation);
  const std::vector<path::Pose> expected = shutter_poses(camera, 3, 0.5);
  ASSERT_EQ(blurred.shutter.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_EQ(blurred.shutter[i].position, expected[i].position);
  EXPECT_TRUE(frame_camera(camera, 3, 0.0).shutter.empty());
}

}  // namespace pathcast::render
