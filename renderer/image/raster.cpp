#include "image/raster.h"

#include <cstring>

namespace pathcast::image {

std::size_t type_size(PixelType type) {
  return type == PixelType::UInt8 ? 1 : type == PixelType::Half ? 2 : 4;
}

const char* to_string(PixelType type) {
  return type == PixelType::UInt8 ? "uint8" : type == PixelType::Half ? "half" : "float";
}

float half_to_float(std::uint16_t h) {
  const std::uint32_t sign = static_cast<std::uint32_t>(h & 0x8000u) << 16;
  std::uint32_t exponent = (h >> 10) & 0x1fu, mantissa = h & 0x3ffu, bits;
  if (exponent == 0x1f) {
    bits = sign | 0x7f800000u | (mantissa << 13);  // inf, NaN
  } else if (exponent != 0) {
    bits = sign | ((exponent + 112) << 23) | (mantissa << 13);
  } else if (mantissa == 0) {
    bits = sign;  // ±0
  } else {
    // Subnormal: normalise the mantissa.
    exponent = 113;
    while ((mantissa & 0x400u) == 0) mantissa <<= 1, --exponent;
    bits = sign | (exponent << 23) | ((mantissa & 0x3ffu) << 13);
  }
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

Raster::Raster(int width, int height, int channels, PixelType type)
    : width_(width), height_(height), channels_(channels), type_(type) {
  bytes_.assign(static_cast<std::size_t>(width) * height * pixel_bytes(), 0);
}

float Raster::get(int x, int y, int c) const {
  const unsigned char* p = pixel(x, y) + c * type_size(type_);
  switch (type_) {
    case PixelType::UInt8:
      return *p / 255.0f;
    case PixelType::Half: {
      std::uint16_t h;
      std::memcpy(&h, p, 2);
      return half_to_float(h);
    }
    case PixelType::Float:
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

}  // namespace pathcast::image
