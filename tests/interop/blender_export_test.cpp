// tools/blender/export_pathcast.py run headless in Blender (only where
// `blender` is installed; skipped with a message otherwise).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "interop_test_util.h"

namespace pathcast::testing {
namespace {

TEST(BlenderExport, AnimatedCameraBecomesAYUpPathcastPath) {
  if (std::system("command -v blender >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "blender is not installed: the Blender hand-off script is not tested here";
  const std::string dir = scratch("blender");
  std::filesystem::create_directories(dir);
  const std::string script = std::string(PATHCAST_SOURCE_DIR) + "/tools/blender/export_pathcast.py";
  // A scene made here: a camera parented to a rig, upright and looking
  // along Blender's +Y, moving from (1, 2, 3) to (1, 5, 3) over frames 1–11.
  std::ofstream(dir + "/setup.py") << R"(import bpy, math, runpy, sys
scene = bpy.context.scene
scene.render.fps = 24
scene.render.fps_base = 1
scene.render.resolution_x, scene.render.resolution_y = 1600, 800
scene.frame_start, scene.frame_end = 1, 11
data = bpy.data.cameras.new("lens")
data.lens, data.sensor_width, data.sensor_fit = 50, 36, 'AUTO'
cam = bpy.data.objects.new("Shot", data)
scene.collection.objects.link(cam)
rig = bpy.data.objects.new("Rig", None)
scene.collection.objects.link(rig)
rig.location = (0, 1, 0)
cam.parent = rig
cam.rotation_euler = (math.radians(90), 0, 0)
for f, y in ((1, 1), (11, 4)):
    cam.location = (1, y, 3)
    cam.keyframe_insert("location", frame=f)
for fc in cam.animation_data.action.fcurves:
    for k in fc.keyframe_points:
        k.interpolation = 'LINEAR'
scene.camera = cam
sys.argv = ["export_pathcast.py", "--", "-o", sys.argv[-1]]
runpy.run_path(")" + script + R"(", run_name="__main__")
)";
  const std::string out = dir + "/shot.yaml";
  const std::string command = "blender -b --factory-startup --python " + dir + "/setup.py -- " + out + " > " +
                              dir + "/blender.log 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << "see " << dir << "/blender.log";
  io::Diagnostics d;
  const path::PathSpec spec = io::load_camera_path(out, d);
  ASSERT_EQ(spec.keys.size(), 11u);
  EXPECT_EQ(spec.fps, 24);
  EXPECT_NEAR(spec.keys[10].t, 10.0 / 24, 1e-12);
  for (int i = 0; i <= 10; ++i) {
    const double y = 2 + 0.3 * i;  // rig + linear location, Blender Z-up
    expect_near(spec.keys[i].position, {1, 3, -y}, 1e-5, "key " + std::to_string(i));
    // Upright, looking along Blender's +Y = pathcast's −Z: the identity.
    EXPECT_LT(angle_between(spec.keys[i].orientation, glm::dquat(1, 0, 0, 0)), 1e-5);
  }
  // Sensor fit AUTO on a 2:1 image: 36 mm across, so tan(v/2) = 18/50/2.
  EXPECT_NEAR(spec.keys[0].fov_deg, 2 * std::atan(18.0 / 50 / 2) * 180 / M_PI, 1e-6);
}

}  // namespace
}  // namespace pathcast::testing
