// Texture sampling of the image module: OpenImageIO's TextureSystem over
// pathcast's decoded, MIP-mapped images (render/texturing.h says how they
// are filtered and why).
#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/texture.h>

#include <algorithm>
#include <cstring>
#include <mutex>
#include <string>
#include <vector>

#include "image_oiio/oiio_module.h"

namespace pathcast_oiio {
namespace {

constexpr int kTile = 64;  // texels per tile side in the cache
constexpr const char* kImageAttribute = "pathcast:image";

// A texture as the module holds it: pathcast's levels (texels not copied).
struct Texture {
  std::vector<PcTextureLevel> levels;
};

// Serves a Texture to the ImageCache as a tiled, MIP-mapped half-float RGB
// image. The texture comes by pointer in the open() config.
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
    texture_ = *static_cast<const Texture* const*>(p->data());
    if (!seek_subimage(0, 0)) return false;
    newspec = m_spec;
    return true;
  }
  bool close() override { return true; }
  int current_subimage() const override { return 0; }
  int current_miplevel() const override { return level_; }
  bool seek_subimage(int subimage, int miplevel) override {
    const PcTextureLevel* l = level_of(subimage, miplevel);
    if (l == nullptr) return false;
    level_ = miplevel;
    m_spec = OIIO::ImageSpec(l->width, l->height, 3, OIIO::TypeDesc::HALF);
    m_spec.tile_width = m_spec.tile_height = kTile;
    m_spec.tile_depth = 1;
    m_spec.attribute("oiio:ColorSpace", "Linear");
    m_spec.attribute("textureformat", "Plain Texture");
    return true;
  }
  // The reads use their own level, not the current one: they change no state.
  bool read_native_scanline(int subimage, int miplevel, int y, int /*z*/, void* data) override {
    const PcTextureLevel* level = level_of(subimage, miplevel);
    if (level == nullptr || y < 0 || y >= level->height) return false;
    const PcTextureLevel& l = *level;
    std::memcpy(data, &l.rgb[3 * static_cast<std::size_t>(y) * l.width], 3 * sizeof(std::uint16_t) * l.width);
    return true;
  }
  bool read_native_tile(int subimage, int miplevel, int x, int y, int /*z*/, void* data) override {
    const PcTextureLevel* level = level_of(subimage, miplevel);
    if (level == nullptr) return false;
    const PcTextureLevel& l = *level;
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
  const PcTextureLevel* level_of(int subimage, int miplevel) const {
    if (texture_ == nullptr || subimage != 0 || miplevel < 0 ||
        miplevel >= static_cast<int>(texture_->levels.size()))
      return nullptr;
    return &texture_->levels[miplevel];
  }

  const Texture* texture_ = nullptr;
  int level_ = 0;
};

OIIO::ImageInput* create_memory_input() { return new MemoryTextureInput; }

// The process's TextureSystem, with its own cache (not OIIO's shared one):
// created once, never destroyed.
OIIO::TextureSystem& texture_system() {
  static OIIO::TextureSystem* const ts = [] {
    OIIO::TextureSystem* t = OIIO::TextureSystem::create(/*shared=*/false);
    t->attribute("max_memory_MB", 1024.0f);
    return t;
  }();
  return *ts;
}

void* texture_add(const char* name, const PcTextureLevel* levels, int level_count, char* error,
                  std::size_t error_size) {
  static std::mutex mutex;
  static std::vector<Texture*> textures;  // alive for the process, as the cache may read them at any time
  const std::lock_guard lock(mutex);
  auto* texture = new Texture{std::vector<PcTextureLevel>(levels, levels + level_count)};
  textures.push_back(texture);
  OIIO::TextureSystem& ts = texture_system();
  const OIIO::ustring file(name);
  OIIO::ImageSpec config;
  const Texture* pointer = texture;
  config.attribute(kImageAttribute, OIIO::TypeDesc::PTR, &pointer);
  ts.imagecache()->add_file(file, &create_memory_input, &config);
  OIIO::TextureSystem::TextureHandle* handle = ts.get_texture_handle(file);
  if (handle == nullptr || !ts.good(handle)) {
    set_error(error, error_size, ts.geterror());
    return nullptr;
  }
  return handle;
}

void* texture_thread() { return texture_system().get_perthread_info(); }

void texture_lookup(void* thread, int count, void* const* textures, const float* coords, float* rgb) {
  OIIO::TextureSystem& ts = texture_system();
  auto* perthread = static_cast<OIIO::TextureSystem::Perthread*>(thread);
  OIIO::TextureOpt opt;
  opt.swrap = opt.twrap = OIIO::TextureOpt::WrapPeriodic;
  opt.mipmode = OIIO::TextureOpt::MipModeAniso;
  opt.interpmode = OIIO::TextureOpt::InterpBilinear;
  opt.anisotropic = 8;
  for (int k = 0; k < count; ++k) {
    const float* c = coords + 6 * k;
    float* texel = rgb + 3 * k;
    texel[0] = texel[1] = texel[2] = 0.0f;
    if (!ts.texture(static_cast<OIIO::TextureSystem::TextureHandle*>(textures[k]), perthread, opt, c[0], c[1],
                    c[2], c[3], c[4], c[5], 3, texel))
      texel[0] = texel[1] = texel[2] = 0.0f;  // cannot happen for an in-memory image; black, not a guess
  }
}

}  // namespace

void fill_textures(PcImageModule& module) {
  module.texture_add = &texture_add;
  module.texture_thread = &texture_thread;
  module.texture_lookup = &texture_lookup;
}

}  // namespace pathcast_oiio
