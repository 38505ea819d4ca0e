// Reading an image through the image module (image_module.h): a file or
// bytes in memory, its header, then its pixels as float or 8-bit.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "image/module_abi.h"

namespace pathcast::image {

using ImageInfo = PcImageInfo;

class ImageFile {
 public:
  // nullptr with the reader's reason in `error` if the image cannot be
  // opened. Throws Error(Internal) if the module cannot be loaded.
  // Memory images pick their reader by `name`'s extension; `bytes` must
  // outlive the ImageFile.
  static std::unique_ptr<ImageFile> open(const std::string& path, PcOpenMode mode, std::string* error);
  static std::unique_ptr<ImageFile> open_memory(const std::string& name, std::span<const unsigned char> bytes,
                                                PcOpenMode mode, std::string* error);
  ~ImageFile();
  ImageFile(const ImageFile&) = delete;
  ImageFile& operator=(const ImageFile&) = delete;

  const ImageInfo& info() const { return info_; }
  // Channels [first, end) of every pixel, rows top to bottom; false with
  // the reason in `error` on failure.
  bool read_float(int first, int end, std::vector<float>& out, std::string* error);
  bool read_u8(int first, int end, std::vector<std::uint8_t>& out, std::string* error);

 private:
  ImageFile(const PcImageModule& module, void* handle, const ImageInfo& info)
      : module_(module), handle_(handle), info_(info) {}
  static std::unique_ptr<ImageFile> open_any(const std::string& path, const unsigned char* bytes,
                                             std::size_t size, PcOpenMode mode, std::string* error);
  bool read(int type, int first, int end, void* pixels, std::string* error);

  const PcImageModule& module_;
  void* handle_;
  ImageInfo info_;
};

// A reader's message on one line (OIIO's can span several).
std::string one_line(std::string text);

}  // namespace pathcast::image
