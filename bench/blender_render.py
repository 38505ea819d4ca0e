# Blender Cycles side of bench/compare_tools.sh, run as
#   blender -b --factory-startup -P blender_render.py -- MESH.ply POSES.csv OUT_DIR WIDTH HEIGHT SUN_X SUN_Y SUN_Z
# One sample, no bounces, no denoising, one sun lamp with shadows; the camera
# follows the poses `pathcast sample` printed (camera looks down its local
# -Z with +Y up, as in pathcast, so position and quaternion go in unchanged).
import csv, math, sys, time
import bpy
from mathutils import Quaternion, Vector

mesh, poses, out_dir, width, height, sx, sy, sz = sys.argv[sys.argv.index("--") + 1:]
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
# Axis conversion off: the PLY is in pathcast's world frame, used as is.
bpy.ops.import_mesh.ply(filepath=mesh)
obj = bpy.context.selected_objects[0]
mat = bpy.data.materials.new("grey")
mat.diffuse_color = (0.8, 0.8, 0.8, 1.0)
obj.data.materials.append(mat)

sun = bpy.data.objects.new("sun", bpy.data.lights.new("sun", type="SUN"))
sun.data.energy = 3.0
sun.rotation_mode = "QUATERNION"
sun.rotation_quaternion = Vector((float(sx), float(sy), float(sz))).to_track_quat("-Z", "Y")  # lamp shines along -Z
scene.collection.objects.link(sun)
world = bpy.data.worlds.new("sky")
world.color = (0.5, 0.6, 0.8)
scene.world = world

cam = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
scene.collection.objects.link(cam)
scene.camera = cam
cam.rotation_mode = "QUATERNION"
cam.data.sensor_fit = "VERTICAL"

r = scene.render
r.engine = "CYCLES"
r.resolution_x, r.resolution_y, r.resolution_percentage = int(width), int(height), 100
r.use_persistent_data = True  # keep the BVH between frames, as pathcast does
r.image_settings.file_format = "PNG"
c = scene.cycles
c.device = "CPU"
c.samples = 1
c.use_adaptive_sampling = False
c.use_denoising = False
c.max_bounces = c.diffuse_bounces = c.glossy_bounces = c.transmission_bounces = 0
c.volume_bounces = c.transparent_max_bounces = 0
c.caustics_reflective = c.caustics_refractive = False

rows = list(csv.DictReader(open(poses)))
times = []
for i, p in enumerate(rows):
    cam.location = (float(p["px"]), float(p["py"]), float(p["pz"]))
    cam.rotation_quaternion = Quaternion((float(p["qw"]), float(p["qx"]), float(p["qy"]), float(p["qz"])))
    cam.data.angle_y = math.radians(float(p["fov_deg"]))
    r.filepath = "%s/blender_%04d.png" % (out_dir, i)
    start = time.time()
    bpy.ops.render.render(write_still=True)
    times.append(time.time() - start)
print("BLENDER_FRAME_SECONDS " + " ".join("%.4f" % t for t in times))
