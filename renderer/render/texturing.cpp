#include "render/texturing.h"

#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/texture.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <map>
#include <mutex>

#include "base/error.h"

namespace pathcast::render {

namespace {

using scene::TextureImage;

constexpr int kTile = 64;  // texels per tile side in the cache
constexpr const char* kImageAttribute = "pathcast:image";

// Serves a decoded TextureImage to the ImageCache as a tiled, MIP-mapped
// half-float RGB image. The image comes by pointer in the open() config.
class MemoryTextureInput final : public OIIO::ImageInput {
 public:
  const char* format_name() const override { return "pathcast-memory"; }
  int supports(OIIO::string_view /*feature*/) const override { return 0; }
  bool valid_file(const std::string& /*filename*/) const override { return true; }
  bool open(const std::string& /*name*/, OIIO::ImageSpec& /*spec*/) override {
    errorfmt("a pathcast texture opens only with its image in the config");
    return false;
  }
  bool open(const std::string& /*name*/, OIIO::ImageSpec& newspec, const OIIO::ImageSpec& config) override {
    const OIIO::ParamValue* p = config.find_attribute(kImageAttribute, OIIO::TypeDesc::PTR);
    if (p == nullptr) return open("", newspec);
    image_ = *static_cast<const TextureImage* const*>(p->data());
    if (!seek_subimage(0, 0)) return false;
    newspec = m_spec;
    return true;
  }
  bool close() override { return true; }
  int current_subimage() const override { return 0; }
  int current_miplevel() const override { return level_; }
  bool seek_subimage(int subimage, int miplevel) override {
    if (image_ == nullptr || subimage != 0 || miplevel < 0 ||
        miplevel >= static_cast<int>(image_->levels.size()))
      return false;
    level_ = miplevel;
    const TextureImage::Level& l = image_->levels[miplevel];
    m_spec = OIIO::ImageSpec(l.width, l.height, 3, OIIO::TypeDesc::HALF);
    m_spec.tile_width = m_spec.tile_height = kTile;
    m_spec.tile_depth = 1;
    m_spec.attribute("oiio:ColorSpace", "Linear");
    m_spec.attribute("textureformat", "Plain Texture");
    return true;
  }
  // The reads use their own level, not the current one: they change no state.
  bool read_native_scanline(int subimage, int miplevel, int y, int /*z*/, void* data) override {
    const TextureImage::Level* level = level_of(subimage, miplevel);
    if (level == nullptr || y < 0 || y >= level->height) return false;
    const TextureImage::Level& l = *level;
    std::memcpy(data, &l.rgb[3 * static_cast<std::size_t>(y) * l.width], 3 * sizeof(std::uint16_t) * l.width);
    return true;
  }
  bool read_native_tile(int subimage, int miplevel, int x, int y, int /*z*/, void* data) override {
    const TextureImage::Level* level = level_of(subimage, miplevel);
    if (level == nullptr) return false;
    const TextureImage::Level& l = *level;
    auto* out = static_cast<std::uint16_t*>(data);
    std::fill(out, out + 3 * kTile * kTile, std::uint16_t{0});  // texels past the image's edge
    const int w = std::min(kTile, l.width - x);
    for (int r = 0; r < kTile && y + r < l.height; ++r)
      if (w > 0)
        std::memcpy(out + 3 * r * kTile, &l.rgb[3 * (static_cast<std::size_t>(y + r) * l.width + x)],
                    3 * sizeof(std::uint16_t) * w);
    return true;
  }

 private:
  const TextureImage::Level* level_of(int subimage, int miplevel) const {
    if (image_ == nullptr || subimage != 0 || miplevel < 0 ||
        miplevel >= static_cast<int>(image_->levels.size()))
      return nullptr;
    return &image_->levels[miplevel];
  }

  const TextureImage* image_ = nullptr;
  int level_ = 0;
};

OIIO::ImageInput* create_memory_input() { return new MemoryTextureInput; }

// The process's TextureSystem, with its own cache (not OIIO's shared one,
// which image writing uses): created once, never destroyed.
OIIO::TextureSystem& texture_system() {
  static OIIO::TextureSystem* const ts = [] {
    OIIO::TextureSystem* t = OIIO::TextureSystem::create(/*shared=*/false);
    t->attribute("max_memory_MB", 1024.0f);
    return t;
  }();
  return *ts;
}

// Handles by image, for the process: a texture is registered once however
// many scenes use it, and the images stay alive while the cache may read them.
struct Registered {
  std::shared_ptr<const TextureImage> image;
  OIIO::TextureSystem::TextureHandle* handle;
};

OIIO::TextureSystem::TextureHandle* handle_for(const std::shared_ptr<const TextureImage>& image) {
  static std::mutex mutex;
  static std::map<const TextureImage*, Registered> registry;
  const std::lock_guard lock(mutex);
  if (auto it = registry.find(image.get()); it != registry.end()) return it->second.handle;
  OIIO::TextureSystem& ts = texture_system();
  const OIIO::ustring name("pathcast-texture:" + std::to_string(registry.size()) + ":" + image->name);
  OIIO::ImageSpec config;
  const TextureImage* pointer = image.get();
  config.attribute(kImageAttribute, OIIO::TypeDesc::PTR, &pointer);
  ts.imagecache()->add_file(name, &create_memory_input, &config);
  OIIO::TextureSystem::TextureHandle* handle = ts.get_texture_handle(name);
  if (handle == nullptr || !ts.good(handle))
    throw Error(ExitCode::Internal, "OpenImageIO refused the texture " + image->name + ": " + ts.geterror());
  registry.emplace(image.get(), Registered{image, handle});
  return handle;
}

float dot3(const float* a, const float* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

// Per triangle, 12 floats: uv0 (2), uv1 − uv0 (2), uv2 − uv0 (2), and the
// world-space gradients of u and v on the triangle's plane (3 + 3).
struct TextureTable::Geometry {
  std::shared_ptr<const TextureImage> image;
  OIIO::TextureSystem::TextureHandle* handle = nullptr;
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
  OIIO::TextureSystem& ts = texture_system();
  if (thread.perthread == nullptr) thread.perthread = ts.get_perthread_info();
  auto* perthread = static_cast<OIIO::TextureSystem::Perthread*>(thread.perthread);
  OIIO::TextureOpt opt;
  opt.swrap = opt.twrap = OIIO::TextureOpt::WrapPeriodic;
  opt.mipmode = OIIO::TextureOpt::MipModeAniso;
  opt.interpmode = OIIO::TextureOpt::InterpBilinear;
  opt.anisotropic = 8;
  for (int k = 0; k < count; ++k) {
    const TextureQuery& q = queries[k];
    const Geometry& geometry = *geometry_[q.geom];
    const float* t = &geometry.triangles[12 * static_cast<std::size_t>(q.prim)];
    const float u = t[0] + q.u * t[2] + q.v * t[4];
    const float v = t[1] + q.u * t[3] + q.v * t[5];
    // Ray differential on the hit's plane: P(x) = o + s(x)·D(x) with
    // s = depth at the hit, so dP/dx = s·(dD/dx − D·(n·dD/dx)/(n·D)).
    float derivative[4];  // ds/dx, dt/dx, ds/dy, dt/dy
    const float nd = dot3(q.n, q.D);
    for (int axis = 0; axis < 2; ++axis) {
      const float* dd = axis == 0 ? q.dDdx : q.dDdy;
      const float along = dot3(q.n, dd) / nd;
      const float dp[3] = {q.depth * (dd[0] - q.D[0] * along), q.depth * (dd[1] - q.D[1] * along),
                           q.depth * (dd[2] - q.D[2] * along)};
      derivative[2 * axis] = dot3(t + 6, dp);
      derivative[2 * axis + 1] = -dot3(t + 9, dp);  // t = 1 − v
    }
    for (float& d : derivative)
      if (!std::isfinite(d)) d = 1.0f;  // a grazing hit: the whole texture's average
    float texel[3] = {0.0f, 0.0f, 0.0f};
    if (!ts.texture(geometry.handle, perthread, opt, u, 1.0f - v, derivative[0], derivative[1], derivative[2],
                    derivative[3], 3, texel))
      texel[0] = texel[1] = texel[2] = 0.0f;  // cannot happen for an in-memory image; black, not a guess
    r[k] *= std::clamp(texel[0], 0.0f, 1.0f);
    g[k] *= std::clamp(texel[1], 0.0f, 1.0f);
    b[k] *= std::clamp(texel[2], 0.0f, 1.0f);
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
