#include "scene/texture_image.h"

#include <Imath/half.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include "base/colour.h"
#include "base/error.h"
#include "image/image_file.h"

namespace pathcast::scene {

namespace {

[[noreturn]] void bad(const std::string& message) { throw Error(ExitCode::DataError, message); }

std::uint16_t to_half(float v) { return Imath::half(v).bits(); }

// Linear float RGB (3 per texel) -> level 0 and its box-filtered MIP chain,
// stored as half. Each coarser level averages 2×2 texels of the one above
// (an odd last row or column is folded into its neighbour's average by
// clamping), in double, so the pyramid is a pure function of the image.
std::shared_ptr<const TextureImage> build_levels(TextureImage image, std::vector<float> rgb, int width,
                                                 int height) {
  std::vector<float> next;
  for (;;) {
    TextureImage::Level level;
    level.width = width, level.height = height;
    level.rgb.resize(rgb.size());
    std::transform(rgb.begin(), rgb.end(), level.rgb.begin(), to_half);
    image.levels.push_back(std::move(level));
    if (width == 1 && height == 1) break;
    const int w = std::max(1, width / 2), h = std::max(1, height / 2);
    next.assign(3 * static_cast<std::size_t>(w) * h, 0.0f);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < 3; ++c) {
          double sum = 0.0;
          for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx) {
              const int sx = std::min(2 * x + dx, width - 1), sy = std::min(2 * y + dy, height - 1);
              sum += rgb[3 * (static_cast<std::size_t>(sy) * width + sx) + c];
            }
          next[3 * (static_cast<std::size_t>(y) * w + x) + c] = static_cast<float>(sum / 4.0);
        }
    rgb.swap(next);
    width = w, height = h;
  }
  return std::make_shared<const TextureImage>(std::move(image));
}

// A decoded image (the image module's, image/image_file.h) -> TextureImage
// (RGB of the first channels, sRGB decoded when the file is integer-valued
// and not declared linear).
std::shared_ptr<const TextureImage> from_file(std::unique_ptr<image::ImageFile> file,
                                              const std::string& error, const std::string& name) {
  if (!file) bad("cannot read image: " + error);
  const image::ImageInfo& native = file->info();
  const int w = native.width, h = native.height, n = native.channels;
  if (w < 1 || h < 1 || n < 1) bad("cannot read image: it has no pixels");
  if (native.depth > 1) bad("cannot use a volume image as a texture");
  if (w > kMaxTextureSide || h > kMaxTextureSide || std::int64_t(w) * h > kMaxTextureTexels)
    bad("image of " + std::to_string(w) + "x" + std::to_string(h) + " texels: the limit is " +
        std::to_string(kMaxTextureSide) + " on a side and 2^28 texels");
  std::vector<float> pixels;
  std::string why;
  if (!file->read_float(0, n, pixels, &why)) bad("cannot read image: " + why);
  TextureImage image;
  image.name = name;
  image.source_channels = n;
  image.source_type = native.type_name;
  image.srgb = !native.is_float && !native.declared_linear;
  const int colour_channels = n >= 3 ? 3 : 1;  // grey (and grey + alpha) is used as RGB
  std::vector<float> rgb(3 * static_cast<std::size_t>(w) * h);
  for (std::size_t i = 0; i < static_cast<std::size_t>(w) * h; ++i)
    for (int c = 0; c < 3; ++c) {
      double v = pixels[i * n + (colour_channels == 3 ? c : 0)];
      if (!std::isfinite(v))
        bad("the image has a non-finite texel (" + std::to_string(i % w) + ", " + std::to_string(i / w) +
            ")");
      v = std::clamp(v, 0.0, 65504.0);  // the largest half
      rgb[3 * i + c] = static_cast<float>(image.srgb ? srgb_to_linear(v) : v);
    }
  return build_levels(std::move(image), std::move(rgb), w, h);
}

// Decoded textures live for the process: scenes and jobs loaded later find
// them here, and the TextureSystem's cache may read their texels at any time.
std::mutex& cache_mutex() {
  static std::mutex m;
  return m;
}
std::map<std::string, std::shared_ptr<const TextureImage>>& cache() {
  static std::map<std::string, std::shared_ptr<const TextureImage>> c;
  return c;
}

template <typename Decode>
std::shared_ptr<const TextureImage> cached(const std::string& key, Decode&& decode) {
  {
    const std::lock_guard lock(cache_mutex());
    if (auto it = cache().find(key); it != cache().end()) return it->second;
  }
  std::shared_ptr<const TextureImage> image = decode();
  const std::lock_guard lock(cache_mutex());
  return cache().emplace(key, std::move(image)).first->second;
}

}  // namespace

std::size_t TextureImage::bytes() const {
  std::size_t n = 0;
  for (const Level& l : levels) n += l.rgb.size() * sizeof(std::uint16_t);
  return n;
}

std::shared_ptr<const TextureImage> load_texture_file(const std::string& path) {
  return cached("file:" + path, [&] {
    std::string error;
    auto file = image::ImageFile::open(path, PC_OPEN_DECODED, &error);
    return from_file(std::move(file), error, path);
  });
}

std::shared_ptr<const TextureImage> load_texture_bytes(const std::string& name,
                                                       std::span<const unsigned char> bytes,
                                                       const std::string& hint) {
  // The bytes are part of the key: the same name in a changed file is another image.
  const std::string key =
      "bytes:" + name + ":" + std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  return cached(key, [&] {
    std::string extension = hint.empty() ? "png" : hint;
    if (extension == "jpeg") extension = "jpg";
    std::string error;
    auto file = image::ImageFile::open_memory("embedded." + extension, bytes, PC_OPEN_DECODED, &error);
    return from_file(std::move(file), error, name);
  });
}

std::shared_ptr<const TextureImage> texture_from_texels(const std::string& name, int width, int height,
                                                        const unsigned char* texels, const char* order) {
  if (width < 1 || height < 1 || width > kMaxTextureSide || height > kMaxTextureSide ||
      std::int64_t(width) * height > kMaxTextureTexels)
    bad("embedded image of " + std::to_string(width) + "x" + std::to_string(height) +
        " texels: out of range");
  const bool bgra = std::string(order) == "bgra";
  TextureImage image;
  image.name = name;
  image.source_channels = 4;
  image.source_type = "uint8";
  image.srgb = true;
  std::vector<float> rgb(3 * static_cast<std::size_t>(width) * height);
  for (std::size_t i = 0; i < static_cast<std::size_t>(width) * height; ++i)
    for (int c = 0; c < 3; ++c)
      rgb[3 * i + c] = static_cast<float>(srgb_to_linear(texels[4 * i + (bgra ? 2 - c : c)] / 255.0));
  return build_levels(std::move(image), std::move(rgb), width, height);
}

}  // namespace pathcast::scene
