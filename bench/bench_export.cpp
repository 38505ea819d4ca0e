// --export-ply: the benchmark scene's triangles (atrium + ground plane, world
// space, exactly what Embree gets) as one binary PLY, for the other tools
// of compare_tools.sh.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "bench_common.h"
#include "bench_options.h"
#include "scene/geometry.h"

namespace pathcast::bench {

int export_ply(std::int64_t triangles, const std::string& file) {
  const scene::SceneGeometry g =
      scene::build_geometry(atrium_scene(triangles, 1280, 720, scene::Integrator::Shaded));
  std::size_t vertices = 0, faces = 0;
  for (const scene::TriangleMesh& m : g.meshes) vertices += m.vertex_count(), faces += m.triangle_count();
  std::ofstream out(file, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + file);
  out << "ply\nformat binary_little_endian 1.0\ncomment pathcast atrium, " << faces << " triangles\n"
      << "element vertex " << vertices << "\nproperty float x\nproperty float y\nproperty float z\n"
      << "element face " << faces << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const scene::TriangleMesh& m : g.meshes)
    out.write(reinterpret_cast<const char*>(m.positions.data()),
              static_cast<std::streamsize>(m.positions.size() * sizeof(float)));
  std::uint32_t base = 0;
  for (const scene::TriangleMesh& m : g.meshes) {
    for (std::size_t t = 0; t < m.triangle_count(); ++t) {
      const unsigned char three = 3;
      const std::int32_t idx[3] = {static_cast<std::int32_t>(base + m.indices[3 * t]),
                                   static_cast<std::int32_t>(base + m.indices[3 * t + 1]),
                                   static_cast<std::int32_t>(base + m.indices[3 * t + 2])};
      out.write(reinterpret_cast<const char*>(&three), 1);
      out.write(reinterpret_cast<const char*>(idx), sizeof idx);
    }
    base += static_cast<std::uint32_t>(m.vertex_count());
  }
  if (!out) throw std::runtime_error("writing " + file + " failed");
  std::printf("wrote %s: %zu vertices, %zu triangles\n", file.c_str(), vertices, faces);
  return 0;
}

}  // namespace pathcast::bench
