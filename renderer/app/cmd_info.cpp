// pathcast info SCENE: what a scene builds into — triangles, spheres,
// bounds, how long the geometry and the BVH take to build, and Embree's
// memory (docs/cli.md), and the base-colour textures its meshes use. Builds the scene exactly as `render`
// does, so it also checks a scene (meshes included) without rendering anything.
#include <cstdio>
#include <memory>
#include <string>

#include "app/commands.h"
#include "io/diagnostics.h"
#include "io/scene_loader.h"
#include "render/embree_scene.h"

namespace pathcast::app {

namespace {

struct InfoOptions {
  std::string scene;
};

// 1234567 -> "1,234,567"
std::string grouped(std::size_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

std::string mib(std::int64_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
  return buf;
}

int run_info(const InfoOptions& o) {
  io::Diagnostics diagnostics;
  const scene::SceneDescription description = io::load_scene(o.scene, diagnostics);
  diagnostics.print(stderr);
  const render::EmbreeScene scene(description);
  const render::SceneStats& s = scene.stats();
  const scene::RenderSettings& r = description.render;

  std::printf("scene        %s\n", o.scene.c_str());
  std::printf("objects      %zu\n", description.objects.size());
  std::printf("triangles    %s\n", grouped(s.triangles).c_str());
  std::printf("vertices     %s\n", grouped(s.vertices).c_str());
  std::printf("spheres      %zu\n", s.spheres);
  std::printf("geometries   %zu\n", s.geometries);
  if (s.degenerate_dropped > 0) std::printf("dropped      %zu degenerate triangles\n", s.degenerate_dropped);
  if (s.empty) {
    std::printf("bounds       (empty scene: sky only)\n");
  } else {
    const glm::dvec3 size = s.bounds_max - s.bounds_min;
    std::printf("bounds       min [%.4g, %.4g, %.4g]  max [%.4g, %.4g, %.4g]  size %.4g x %.4g x %.4g\n",
                s.bounds_min.x, s.bounds_min.y, s.bounds_min.z, s.bounds_max.x, s.bounds_max.y,
                s.bounds_max.z, size.x, size.y, size.z);
  }
  if (!s.textures.empty()) {
    std::size_t bytes = 0;
    for (const render::TextureStat& t : s.textures) bytes += t.bytes;
    std::printf("textures     %zu (%s decoded, linear half-float MIP chains)\n", s.textures.size(),
                mib(bytes).c_str());
    for (const render::TextureStat& t : s.textures)
      std::printf("  %s  %dx%d, %d levels, %d channels %s%s\n", t.name.c_str(), t.width, t.height, t.levels,
                  t.source_channels, t.source_type.c_str(), t.srgb ? " sRGB" : " linear");
  }
  std::printf("geometry     %.3f s (mesh import, generators, transforms)\n", s.geometry_seconds);
  std::printf("bvh build    %.3f s\n", s.build_seconds);
  std::printf("memory       %s (Embree, after the build; peak %s)\n", mib(s.memory_bytes).c_str(),
              mib(s.peak_memory_bytes).c_str());
  std::printf("render       %dx%d, spp %d, %s, ao_samples %d, denoise %s\n", r.width, r.height, r.spp,
              std::string(scene::to_string(r.integrator)).c_str(), r.ao_samples,
              scene::denoises(r) ? "on"
              : r.denoise        ? "on (no effect with this integrator)"
                                 : "off");
  return 0;
}

void define_info(CLI::App* sub, InfoOptions& o) {
  add_scene_argument(*sub, o.scene);
  sub->footer("Exit status: 0 ok, 65 bad scene data (meshes included), 66 scene or mesh file missing.\n");
}

}  // namespace

const DefineCommand kDefineInfo = define_command<InfoOptions, define_info, run_info>;

}  // namespace pathcast::app
