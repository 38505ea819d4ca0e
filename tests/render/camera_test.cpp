#include "render/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "render_helpers.h"

namespace pathcast::render {
namespace {

TEST(PinholeCamera, CentreOfTheImageLooksDownMinusZ) {
  const PinholeCamera cam(testing::pose_at({1, 2, 3}, {1, 0, 0, 0}, 60.0), 64, 48);
  const glm::dvec3 d = cam.camera_direction(32.0, 24.0);
  EXPECT_NEAR(d.x, 0.0, 1e-15);
  EXPECT_NEAR(d.y, 0.0, 1e-15);
  EXPECT_NEAR(d.z, -1.0, 1e-15);
}

TEST(PinholeCamera, PixelCentresFollowTheSpecFormula) {
  const int w = 64, h = 48;
  const double fov = 50.0, t = std::tan(0.5 * fov * M_PI / 180.0), a = double(w) / h;
  const PinholeCamera cam(testing::pose_at({0, 0, 0}, {1, 0, 0, 0}, fov), w, h);
  for (int y : {0, 13, 47})
    for (int x : {0, 31, 63}) {
      const glm::dvec3 expected = glm::normalize(
          glm::dvec3((2.0 * (x + 0.5) / w - 1.0) * a * t, (1.0 - 2.0 * (y + 0.5) / h) * t, -1.0));
      const glm::dvec3 d = cam.camera_direction(x + 0.5, y + 0.5);
      EXPECT_NEAR(glm::length(d - expected), 0.0, 1e-15) << x << "," << y;
    }
  // Pixel (0,0) is top-left: up and to the left.
  const glm::dvec3 tl = cam.camera_direction(0.5, 0.5);
  EXPECT_LT(tl.x, 0.0);
  EXPECT_GT(tl.y, 0.0);
  // The top edge of the image is at the vertical half-angle.
  const glm::dvec3 top = cam.camera_direction(32.0, 0.0);
  EXPECT_NEAR(std::atan2(top.y, -top.z), 0.5 * fov * M_PI / 180.0, 1e-12);
}

TEST(PinholeCamera, OrientationRotatesCameraIntoWorld) {
  // 90° about +Y: the camera's −Z becomes world −X.
  const glm::dquat q = glm::angleAxis(M_PI / 2, glm::dvec3(0, 1, 0));
  const PinholeCamera cam(testing::pose_at({0, 0, 0}, q, 40.0), 32, 32);
  const glm::dvec3 d = cam.world_direction(16.0, 16.0);
  EXPECT_NEAR(d.x, -1.0, 1e-12);
  EXPECT_NEAR(d.y, 0.0, 1e-12);
  EXPECT_NEAR(d.z, 0.0, 1e-12);
  EXPECT_NEAR(cam.view_depth({-5, 0.3, 0.2}), 5.0, 1e-12);
  const glm::dvec4 p = cam.world_to_camera() * glm::dvec4(-5, 0.3, 0.2, 1.0);
  EXPECT_NEAR(p.z, -5.0, 1e-12);
}

TEST(PinholeCamera, FloatBasisMatchesTheExactDirection) {
  const glm::dquat q = testing::look_at({1, 2, 3}, {-2, 0.5, -4});
  const PinholeCamera cam(testing::pose_at({1, 2, 3}, q, 55.0), 80, 45);
  const auto& b = cam.basis();
  for (double px : {0.5, 40.0, 79.5})
    for (double py : {0.5, 22.5, 44.5}) {
      const double fx = px * b.two_over_width - 1.0, fy = 1.0 - py * b.two_over_height;
      glm::dvec3 d;
      for (int k = 0; k < 3; ++k) d[k] = fx * b.right[k] + fy * b.up[k] + b.forward[k];
      EXPECT_NEAR(glm::length(glm::normalize(d) - cam.world_direction(px, py)), 0.0, 1e-6);
    }
}

}  // namespace
}  // namespace pathcast::render
