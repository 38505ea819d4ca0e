# POV-Ray side of bench/compare_tools.sh: writes the mesh as a mesh2 include
# and an animation scene whose frame k takes the k-th pose `pathcast sample`
# printed. POV-Ray is left-handed, so world z is negated for the mesh, the
# camera vectors and the light alike (a mirror of everything: the image is
# the same, not mirrored, because the camera's right/up/direction vectors
# are mirrored with the scene).
#   python3 pov_scene.py MESH.ply POSES.csv OUT_DIR WIDTH HEIGHT SUN_X SUN_Y SUN_Z
import csv, math, struct, sys

mesh, poses, out, width, height, sx, sy, sz = sys.argv[1:]
aspect = float(width) / float(height)

with open(mesh, "rb") as f:
    header = b""
    while not header.endswith(b"end_header\n"):
        header += f.readline()
    words = header.decode().split()
    nv = int(words[words.index("vertex") + 1])
    nf = int(words[words.index("face") + 1])
    verts = struct.unpack("<%df" % (3 * nv), f.read(12 * nv))
    faces = f.read(13 * nf)

with open(out + "/atrium.inc", "w") as o:
    o.write("#declare Atrium = mesh2 {\n vertex_vectors { %d,\n" % nv)
    o.write(",\n".join("<%.7g,%.7g,%.7g>" % (verts[3 * i], verts[3 * i + 1], -verts[3 * i + 2]) for i in range(nv)))
    o.write("\n }\n face_indices { %d,\n" % nf)
    rows = []
    for i in range(nf):
        a, b, c = struct.unpack_from("<3i", faces, 13 * i + 1)
        rows.append("<%d,%d,%d>" % (a, b, c))
    o.write(",\n".join(rows))
    o.write("\n }\n texture { pigment { rgb 0.8 } finish { ambient 0 diffuse 0.8 } }\n}\n")


def rotate(q, v):  # q = (w, x, y, z) applied to v
    w, x, y, z = q
    vx, vy, vz = v
    tx, ty, tz = 2 * (y * vz - z * vy), 2 * (z * vx - x * vz), 2 * (x * vy - y * vx)
    return (vx + w * tx + (y * tz - z * ty), vy + w * ty + (z * tx - x * tz), vz + w * tz + (x * ty - y * tx))


def pov(v, s=1.0):
    return "<%.9g,%.9g,%.9g>" % (s * v[0], s * v[1], -s * v[2])


loc, right, up, direction = [], [], [], []
for p in csv.DictReader(open(poses)):
    q = tuple(float(p[k]) for k in ("qw", "qx", "qy", "qz"))
    h = 2 * math.tan(math.radians(float(p["fov_deg"])) / 2)
    loc.append(pov((float(p["px"]), float(p["py"]), float(p["pz"]))))
    right.append(pov(rotate(q, (1, 0, 0)), h * aspect))
    up.append(pov(rotate(q, (0, 1, 0)), h))
    direction.append(pov(rotate(q, (0, 0, -1))))

with open(out + "/scene.pov", "w") as o:
    o.write('#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n#include "atrium.inc"\n')
    for name, values in (("Loc", loc), ("Right", right), ("Up", up), ("Dir", direction)):
        o.write("#declare %s = array[%d] { %s };\n" % (name, len(values), ", ".join(values)))
    o.write("camera { perspective location Loc[frame_number] right Right[frame_number] up Up[frame_number] "
            "direction Dir[frame_number] }\n")
    o.write("light_source { %s color rgb 1 parallel point_at <0,0,0> }\n" % pov((-float(sx), -float(sy), -float(sz)), 1000))
    o.write("background { rgb <0.5,0.6,0.8> }\nobject { Atrium }\n")
print("pov: %d vertices, %d triangles, %d poses" % (nv, nf, len(loc)))
