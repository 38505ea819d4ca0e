// Base-colour textures as data: an image file (or an image embedded in a
// mesh file) decoded once, converted to linear RGB and MIP-mapped, ready for
// render/texturing to hand to the image module's texture sampler
// (image/module_abi.h). Files are decoded by the image module (OpenImageIO).
//
// Colour: 8- and 16-bit images are sRGB-encoded (PNG/JPEG base colours are,
// and glTF says so) unless the file declares itself linear; they are decoded
// with the sRGB transfer function here, before any filtering, so filtering
// and MIP-mapping average light, not code values. Float images (EXR, HDR)
// are linear already. Alpha is ignored; a grey image is used as RGB.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace pathcast::scene {

struct TextureImage {
  struct Level {
    int width = 0, height = 0;
    std::vector<std::uint16_t> rgb;  // half floats (IEEE binary16), 3 per texel, rows top to bottom
  };
  std::string name;           // the file as resolved, or "MESH[*N]" for an embedded image
  int source_channels = 0;    // channels of the file
  std::string source_type;    // pixel type of the file ("uint8", "half", ...)
  bool srgb = false;          // decoded from sRGB
  std::vector<Level> levels;  // level 0 = full resolution, then halves down to 1×1

  int width() const { return levels.front().width; }
  int height() const { return levels.front().height; }
  std::size_t bytes() const;
};

inline constexpr int kMaxTextureSide = 32768;
inline constexpr std::int64_t kMaxTextureTexels = std::int64_t(1) << 28;

// A texture file, decoded once per process: the same resolved path returns
// the same image (scenes and jobs share it). Errors are Error(DataError) with
// a message that does not name the file (the caller knows where it comes from).
std::shared_ptr<const TextureImage> load_texture_file(const std::string& path);

// An image embedded in a mesh file: compressed bytes (PNG, JPEG, ...; `hint`
// is assimp's format hint, e.g. "png"), decoded once per (name, bytes).
std::shared_ptr<const TextureImage> load_texture_bytes(const std::string& name,
                                                       std::span<const unsigned char> bytes,
                                                       const std::string& hint);

// Raw 8-bit sRGB texels, rows top to bottom, 4 bytes each in `order`
// ("bgra" for assimp's aiTexel, "rgba").
std::shared_ptr<const TextureImage> texture_from_texels(const std::string& name, int width, int height,
                                                        const unsigned char* texels, const char* order);

}  // namespace pathcast::scene
