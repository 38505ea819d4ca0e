#include "image/image_file.h"

#include "image/image_module.h"

namespace pathcast::image {
namespace {

constexpr std::size_t kErrorSize = 1024;

}  // namespace

std::string one_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text.empty() ? "unknown error" : text;
}

std::unique_ptr<ImageFile> ImageFile::open_any(const std::string& path, const unsigned char* bytes,
                                               std::size_t size, PcOpenMode mode, std::string* error) {
  const PcImageModule& module = image_module();
  ImageInfo info{};
  char message[kErrorSize] = "";
  void* handle = module.open(path.c_str(), bytes, size, mode, &info, message, sizeof message);
  if (handle == nullptr) {
    if (error) *error = one_line(message);
    return nullptr;
  }
  return std::unique_ptr<ImageFile>(new ImageFile(module, handle, info));
}

std::unique_ptr<ImageFile> ImageFile::open(const std::string& path, PcOpenMode mode, std::string* error) {
  return open_any(path, nullptr, 0, mode, error);
}

std::unique_ptr<ImageFile> ImageFile::open_memory(const std::string& name,
                                                  std::span<const unsigned char> bytes, PcOpenMode mode,
                                                  std::string* error) {
  // A non-null pointer even for no bytes: null means "a file" to the module.
  static const unsigned char empty = 0;
  return open_any(name, bytes.empty() ? &empty : bytes.data(), bytes.size(), mode, error);
}

ImageFile::~ImageFile() { module_.close(handle_); }

bool ImageFile::read(int type, int first, int end, void* pixels, std::string* error) {
  char message[kErrorSize] = "";
  if (module_.read(handle_, type, first, end, pixels, message, sizeof message)) return true;
  if (error) *error = one_line(message);
  return false;
}

bool ImageFile::read_float(int first, int end, std::vector<float>& out, std::string* error) {
  out.resize(static_cast<std::size_t>(info_.width) * info_.height * (end - first));
  return read(PC_FLOAT, first, end, out.data(), error);
}

bool ImageFile::read_u8(int first, int end, std::vector<std::uint8_t>& out, std::string* error) {
  out.resize(static_cast<std::size_t>(info_.width) * info_.height * (end - first));
  return read(PC_UINT8, first, end, out.data(), error);
}

}  // namespace pathcast::image
