// A plain in-memory image: width × height pixels of `channels` values of
// one type, rows top to bottom, contiguous. What the plots draw into and
// compare composes from — no image library involved.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pathcast::image {

enum class PixelType { UInt8, Half, Float };

std::size_t type_size(PixelType type);
const char* to_string(PixelType type);  // "uint8", "half", "float"

// IEEE binary16 bits -> float, exactly (every half is a float).
float half_to_float(std::uint16_t bits);

class Raster {
 public:
  Raster() = default;
  // All values zero.
  Raster(int width, int height, int channels, PixelType type);

  int width() const { return width_; }
  int height() const { return height_; }
  int channels() const { return channels_; }
  PixelType type() const { return type_; }
  bool empty() const { return bytes_.empty(); }
  std::size_t pixel_bytes() const { return channels_ * type_size(type_); }
  std::size_t row_bytes() const { return width_ * pixel_bytes(); }

  unsigned char* data() { return bytes_.data(); }
  const unsigned char* data() const { return bytes_.data(); }
  unsigned char* pixel(int x, int y) { return data() + y * row_bytes() + x * pixel_bytes(); }
  const unsigned char* pixel(int x, int y) const { return data() + y * row_bytes() + x * pixel_bytes(); }

  // Channel c of pixel (x, y) as a float: 8-bit values as v/255.
  float get(int x, int y, int c) const;

 private:
  int width_ = 0, height_ = 0, channels_ = 0;
  PixelType type_ = PixelType::UInt8;
  std::vector<unsigned char> bytes_;
};

}  // namespace pathcast::image
