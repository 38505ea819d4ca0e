"""Export the active camera's animation from Blender to a pathcast camera path.

Run headless on a .blend file:

    blender -b scene.blend --python tools/blender/export_pathcast.py -- -o shot.yaml
            [--camera NAME] [--start F] [--end F] [--step N]

or from Blender's Python console / Text Editor: `export_camera(bpy.context.scene, path)`.

Every frame of the scene's range is baked from the camera's world matrix, so
parents, constraints, drivers and any F-curve interpolation come out as
Blender shows them. Frame f becomes a key at t = (f - start) / fps with
fps = render.fps / render.fps_base; the path is written with `fps:` of the
scene, squad + bezier, so `pathcast render` at that fps shows exactly
Blender's frames (and moves smoothly between them for motion blur).

Conventions (pathcast docs/motion.md#conventions): Blender's camera looks down its local -Z
with +Y up, as pathcast's; Blender's world is Z-up, pathcast's Y-up, so the
world is turned -90 degrees about X: (x, y, z) -> (x, z, -y). The vertical
field of view follows Blender's sensor fit and the render aspect ratio.
Only perspective cameras are exported.
"""

import argparse
import math
import sys

try:
    import bpy  # noqa: F401  (present only inside Blender)
    from mathutils import Matrix, Quaternion
except ImportError:  # pragma: no cover - imported outside Blender for the docs
    bpy = None

# -90 degrees about X: Blender's Z-up world into pathcast's Y-up world.
_HALF = math.sqrt(0.5)


def _to_pathcast(location, rotation):
    """Position and quaternion (w, x, y, z) in pathcast's world."""
    x, y, z = location
    c = Quaternion((_HALF, -_HALF, 0.0, 0.0))
    q = c @ rotation
    return (x, z, -y), (q.w, q.x, q.y, q.z)


def vertical_fov_deg(scene, camera_data):
    """Blender's vertical field of view for the scene's render aspect."""
    r = scene.render
    aspect = (r.resolution_x * r.pixel_aspect_x) / (r.resolution_y * r.pixel_aspect_y)
    lens = camera_data.lens
    fit = camera_data.sensor_fit
    if fit == 'VERTICAL':
        return math.degrees(2.0 * math.atan(camera_data.sensor_height / (2.0 * lens)))
    if fit == 'AUTO' and aspect < 1.0:
        return math.degrees(2.0 * math.atan(camera_data.sensor_width / (2.0 * lens)))
    horizontal = 2.0 * math.atan(camera_data.sensor_width / (2.0 * lens))
    return math.degrees(2.0 * math.atan(math.tan(horizontal / 2.0) / aspect))


def _num(v):
    """Shortest text that reads back as the same double; no '-0'."""
    if v == 0.0:
        return "0"
    if v == int(v) and abs(v) < 1e15:
        return str(int(v))
    return repr(float(v))


def export_camera(scene, path, camera=None, start=None, end=None, step=1):
    """Writes the camera's animation to `path`; returns the number of keys."""
    camera = camera or scene.camera
    if camera is None or camera.type != 'CAMERA':
        raise ValueError("no active camera: set the scene camera or pass --camera")
    if camera.data.type != 'PERSP':
        raise ValueError("camera '%s' is %s: pathcast renders perspective cameras" % (camera.name, camera.data.type))
    start = scene.frame_start if start is None else start
    end = scene.frame_end if end is None else end
    if end - start < step:
        raise ValueError("frames %d to %d: a camera path needs at least 2 keys" % (start, end))
    fps = scene.render.fps / scene.render.fps_base
    keep = scene.frame_current
    lines = [
        "# Exported from Blender by tools/blender/export_pathcast.py",
        "# camera '%s', frames %d to %d (step %d) at %s fps; frame f is t = (f - %d) / fps." % (
            camera.name, start, end, step, _num(fps), start),
        "# Blender is Z-up, pathcast Y-up: the world is turned -90 degrees about X, (x, y, z) -> (x, z, -y);",
        "# both cameras look down their local -Z with +Y up. Every frame is a key (parents, constraints",
        "# and F-curves baked): squad + bezier through them gives Blender's frames at this fps.",
        "camera-path: 1",
        "fps: %s" % _num(fps),
        "interpolation:",
        "  orientation: squad",
        "  position: bezier",
        "keys:",
    ]
    previous = None
    count = 0
    try:
        for frame in range(start, end + 1, step):
            scene.frame_set(frame)
            location, rotation, _scale = camera.matrix_world.decompose()
            p, q = _to_pathcast(location, rotation)
            if previous is not None and sum(a * b for a, b in zip(q, previous)) < 0.0:
                q = tuple(-c for c in q)  # one hemisphere from key to key (docs/motion.md#quaternion-basics)
            previous = q
            lines.append("  - t: %s" % _num((frame - start) / fps))
            lines.append("    position: [%s]" % ", ".join(_num(c) for c in p))
            lines.append("    quat_wxyz: [%s]" % ", ".join(_num(c) for c in q))
            lines.append("    fov_deg: %s" % _num(vertical_fov_deg(scene, camera.data)))
            count += 1
    finally:
        scene.frame_set(keep)
    with open(path, "w", encoding="utf-8") as out:
        out.write("\n".join(lines) + "\n")
    return count


def main(argv):
    parser = argparse.ArgumentParser(prog="export_pathcast.py", description=__doc__.split("\n")[0])
    parser.add_argument("-o", "--output", required=True, help="camera path to write (YAML)")
    parser.add_argument("--camera", help="camera object name (default: the scene camera)")
    parser.add_argument("--start", type=int, help="first frame (default: the scene's)")
    parser.add_argument("--end", type=int, help="last frame (default: the scene's)")
    parser.add_argument("--step", type=int, default=1, help="bake every N-th frame (default 1)")
    args = parser.parse_args(argv)
    scene = bpy.context.scene
    camera = None
    if args.camera:
        camera = bpy.data.objects.get(args.camera)
        if camera is None:
            raise SystemExit("export_pathcast.py: no object named '%s'" % args.camera)
    n = export_camera(scene, args.output, camera, args.start, args.end, max(1, args.step))
    print("export_pathcast.py: wrote %s: %d keys" % (args.output, n))


if __name__ == "__main__" and bpy is not None:
    main(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else [])
