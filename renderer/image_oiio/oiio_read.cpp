// Image reading of the image module: OpenImageIO's readers behind the plain
// interface of image/module_abi.h.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <string>

#include "image_oiio/oiio_module.h"

namespace pathcast_oiio {

void set_error(char* error, std::size_t size, const std::string& text) {
  if (error == nullptr || size == 0) return;
  const std::size_t n = std::min(size - 1, text.size());
  std::memcpy(error, text.data(), n);
  error[n] = '\0';
}

namespace {

void copy_name(char* out, std::size_t size, const std::string& text) { set_error(out, size, text); }

bool linear(const OIIO::ImageSpec& spec) {
  std::string space = spec.get_string_attribute("oiio:ColorSpace");
  std::transform(space.begin(), space.end(), space.begin(), [](unsigned char c) { return std::tolower(c); });
  return space == "linear" || space == "scene_linear" || space == "lin_srgb";
}

void describe(const OIIO::ImageSpec& spec, const char* format_name, PcImageInfo* info) {
  *info = PcImageInfo{};
  info->width = spec.width;
  info->height = spec.height;
  info->depth = spec.depth;
  info->channels = spec.nchannels;
  info->is_float = spec.format.is_floating_point() ? 1 : 0;
  info->declared_linear = linear(spec) ? 1 : 0;
  info->r = spec.channelindex("R");
  info->g = spec.channelindex("G");
  info->b = spec.channelindex("B");
  copy_name(info->type_name, sizeof info->type_name, spec.format.c_str());
  copy_name(info->format_name, sizeof info->format_name, format_name);
}

// An open image: a reader (frames) or a whole decoded buffer (textures),
// each read as pathcast did before the module existed.
struct Image {
  std::unique_ptr<OIIO::ImageInput> input;
  std::unique_ptr<OIIO::Filesystem::IOMemReader> memory;
  std::unique_ptr<OIIO::ImageBuf> decoded;
};

void* open_image(const char* path, const unsigned char* bytes, std::size_t size, int mode, PcImageInfo* info,
                 char* error, std::size_t error_size) {
  auto image = std::make_unique<Image>();
  if (bytes != nullptr) image->memory = std::make_unique<OIIO::Filesystem::IOMemReader>(bytes, size);
  if (mode == PC_OPEN_DECODED) {
    image->decoded = std::make_unique<OIIO::ImageBuf>(path, 0, 0, nullptr, nullptr, image->memory.get());
    OIIO::ImageBuf& buf = *image->decoded;
    if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
      set_error(error, error_size, buf.geterror());
      return nullptr;
    }
    describe(buf.nativespec(), buf.file_format_name().c_str(), info);
    return image.release();
  }
  if (image->memory) {
    OIIO::ImageSpec config;
    void* proxy = image->memory.get();
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    image->input = OIIO::ImageInput::open(path, &config);
  } else {
    image->input = OIIO::ImageInput::open(path);
  }
  if (!image->input) {
    set_error(error, error_size, OIIO::geterror());
    return nullptr;
  }
  describe(image->input->spec(), image->input->format_name(), info);
  return image.release();
}

int read_image(void* handle, int type, int first, int end, void* pixels, char* error,
               std::size_t error_size) {
  Image& image = *static_cast<Image*>(handle);
  const OIIO::TypeDesc format = type == PC_UINT8 ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT;
  if (image.decoded) {
    OIIO::ImageBuf& buf = *image.decoded;
    const OIIO::ImageSpec& native = buf.nativespec();
    const OIIO::ROI roi(native.x, native.x + native.width, native.y, native.y + native.height, 0, 1, first,
                        end);
    if (buf.get_pixels(roi, format, pixels)) return 1;
    set_error(error, error_size, buf.geterror());
    return 0;
  }
  if (image.input->read_image(0, 0, first, end, format, pixels)) return 1;
  set_error(error, error_size, image.input->geterror());
  return 0;
}

void close_image(void* handle) { delete static_cast<Image*>(handle); }

}  // namespace

void fill_reading(PcImageModule& module) {
  module.open = &open_image;
  module.read = &read_image;
  module.close = &close_image;
}

}  // namespace pathcast_oiio

extern "C" __attribute__((visibility("default"))) const PcImageModule* pathcast_image_module(void) {
  static const PcImageModule module = [] {
    PcImageModule m{};
    m.abi = PATHCAST_IMAGE_ABI;
    m.library_version = OIIO_VERSION_STRING;
    pathcast_oiio::fill_reading(m);
    pathcast_oiio::fill_textures(m);
    return m;
  }();
  return &module;
}
