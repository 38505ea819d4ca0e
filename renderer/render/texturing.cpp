#include "render/texturing.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <map>
#include <mutex>

#include "base/error.h"
#include "image/image_module.h"

namespace pathcast::render {

namespace {

using scene::TextureImage;

constexpr int kMaxLookups = 64;  // lookups handed to the image module at once

// Handles by image, for the process: a texture is registered once however
// many scenes use it, and the images stay alive while the module's cache
// may read their texels (image/module_abi.h).
struct Registered {
  std::shared_ptr<const TextureImage> image;
  void* handle;
};

void* handle_for(const std::shared_ptr<const TextureImage>& image) {
  static std::mutex mutex;
  static std::map<const TextureImage*, Registered> registry;
  const std::lock_guard lock(mutex);
  if (auto it = registry.find(image.get()); it != registry.end()) return it->second.handle;
  const PcImageModule& module = image::image_module();
  const std::string name = "pathcast-texture:" + std::to_string(registry.size()) + ":" + image->name;
  std::vector<PcTextureLevel> levels;
  for (const TextureImage::Level& l : image->levels) levels.push_back({l.width, l.height, l.rgb.data()});
  char error[1024] = "";
  void* handle =
      module.texture_add(name.c_str(), levels.data(), static_cast<int>(levels.size()), error, sizeof error);
  if (handle == nullptr)
    throw Error(ExitCode::Internal, "OpenImageIO refused the texture " + image->name + ": " + error);
  registry.emplace(image.get(), Registered{image, handle});
  return handle;
}

float dot3(const float* a, const float* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

// Per triangle, 12 floats: uv0 (2), uv1 − uv0 (2), uv2 − uv0 (2), and the
// world-space gradients of u and v on the triangle's plane (3 + 3).
struct TextureTable::Geometry {
  std::shared_ptr<const TextureImage> image;
  void* handle = nullptr;
  std::vector<float> triangles;
};

TextureTable::TextureTable(std::size_t geometries) : flags_(geometries + 1, 0), geometry_(geometries) {}
TextureTable::~TextureTable() = default;

void TextureTable::add(unsigned geom_id, const scene::TriangleMesh& mesh) {
  auto g = std::make_unique<Geometry>();
  g->image = mesh.texture;
  g->handle = handle_for(mesh.texture);
  g->triangles.resize(12 * mesh.triangle_count());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::uint32_t i[3] = {mesh.indices[3 * t], mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]};
    const glm::dvec3 p0 = mesh.vertex(i[0]), e1 = mesh.vertex(i[1]) - p0, e2 = mesh.vertex(i[2]) - p0;
    const glm::dvec2 uv0(mesh.uvs[2 * i[0]], mesh.uvs[2 * i[0] + 1]);
    const glm::dvec2 d1 = glm::dvec2(mesh.uvs[2 * i[1]], mesh.uvs[2 * i[1] + 1]) - uv0;
    const glm::dvec2 d2 = glm::dvec2(mesh.uvs[2 * i[2]], mesh.uvs[2 * i[2] + 1]) - uv0;
    // Gradients of the barycentrics b1, b2 in the plane: grad·e1 and grad·e2
    // give (1, 0) and (0, 1); then grad u = du1·grad b1 + du2·grad b2.
    const glm::dvec3 n = glm::cross(e1, e2);
    const double nn = glm::dot(n, n);  // > 0: degenerate triangles were dropped
    const glm::dvec3 g1 = glm::cross(e2, n) / nn, g2 = glm::cross(n, e1) / nn;
    const glm::dvec3 gu = d1.x * g1 + d2.x * g2, gv = d1.y * g1 + d2.y * g2;
    const double values[12] = {uv0.x, uv0.y, d1.x, d1.y, d2.x, d2.y, gu.x, gu.y, gu.z, gv.x, gv.y, gv.z};
    for (int k = 0; k < 12; ++k) g->triangles[12 * t + k] = static_cast<float>(values[k]);
  }
  flags_[geom_id] = 1;
  geometry_[geom_id] = std::move(g);
}

void TextureTable::apply(const TextureQuery* queries, int count, float* r, float* g, float* b,
                         TextureThread& thread) const {
  const PcImageModule& module = image::image_module();
  if (thread.perthread == nullptr) thread.perthread = module.texture_thread();
  void* handles[kMaxLookups];
  float coords[6 * kMaxLookups], texels[3 * kMaxLookups];
  for (int first = 0; first < count; first += kMaxLookups) {
    const int n = std::min(kMaxLookups, count - first);
    for (int k = 0; k < n; ++k) {
      const TextureQuery& q = queries[first + k];
      const Geometry& geometry = *geometry_[q.geom];
      const float* t = &geometry.triangles[12 * static_cast<std::size_t>(q.prim)];
      const float u = t[0] + q.u * t[2] + q.v * t[4];
      const float v = t[1] + q.u * t[3] + q.v * t[5];
      // Ray differential on the hit's plane: P(x) = o + s(x)·D(x) with
      // s = depth at the hit, so dP/dx = s·(dD/dx − D·(n·dD/dx)/(n·D)).
      float* c = coords + 6 * k;  // s, t, ds/dx, dt/dx, ds/dy, dt/dy
      const float nd = dot3(q.n, q.D);
      for (int axis = 0; axis < 2; ++axis) {
        const float* dd = axis == 0 ? q.dDdx : q.dDdy;
        const float along = dot3(q.n, dd) / nd;
        const float dp[3] = {q.depth * (dd[0] - q.D[0] * along), q.depth * (dd[1] - q.D[1] * along),
                             q.depth * (dd[2] - q.D[2] * along)};
        c[2 + 2 * axis] = dot3(t + 6, dp);
        c[3 + 2 * axis] = -dot3(t + 9, dp);  // t = 1 − v
      }
      for (int d = 2; d < 6; ++d)
        if (!std::isfinite(c[d])) c[d] = 1.0f;  // a grazing hit: the whole texture's average
      c[0] = u;
      c[1] = 1.0f - v;
      handles[k] = geometry.handle;
    }
    module.texture_lookup(thread.perthread, n, handles, coords, texels);
    for (int k = 0; k < n; ++k) {
      const float* texel = texels + 3 * k;
      r[first + k] *= std::clamp(texel[0], 0.0f, 1.0f);
      g[first + k] *= std::clamp(texel[1], 0.0f, 1.0f);
      b[first + k] *= std::clamp(texel[2], 0.0f, 1.0f);
    }
  }
}

std::vector<TextureStat> TextureTable::stats() const {
  std::vector<TextureStat> out;
  std::vector<const TextureImage*> seen;
  for (const auto& g : geometry_) {
    if (!g || std::find(seen.begin(), seen.end(), g->image.get()) != seen.end()) continue;
    seen.push_back(g->image.get());
    const TextureImage& i = *g->image;
    out.push_back({i.name, i.width(), i.height(), static_cast<int>(i.levels.size()), i.source_channels,
                   i.source_type, i.srgb, i.bytes()});
  }
  return out;
}

}  // namespace pathcast::render
