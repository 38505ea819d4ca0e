#include "image/png_encoder.h"

#include <libdeflate.h>

#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "base/error.h"

namespace pathcast::image {
namespace {

void put32(std::vector<unsigned char>& out, std::uint32_t v) {
  const unsigned char b[4] = {static_cast<unsigned char>(v >> 24), static_cast<unsigned char>(v >> 16),
                              static_cast<unsigned char>(v >> 8), static_cast<unsigned char>(v)};
  out.insert(out.end(), b, b + 4);
}

void chunk(std::vector<unsigned char>& out, const char type[4], const unsigned char* data, std::size_t size) {
  put32(out, static_cast<std::uint32_t>(size));
  const std::size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  if (size > 0) out.insert(out.end(), data, data + size);
  put32(out, libdeflate_crc32(0, &out[start], size + 4));
}

int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : (pb <= pc ? b : c);
}

// Row `cur` filtered with `type` into out (1 + n bytes, the type first);
// `prev` is the row above (zeros for the first), bpp the bytes per pixel.
void filter_row(int type, const std::uint8_t* cur, const std::uint8_t* prev, std::size_t n, int bpp,
                unsigned char* out) {
  out[0] = static_cast<unsigned char>(type);
  unsigned char* o = out + 1;
  for (std::size_t i = 0; i < n; ++i) {
    const int a = i >= static_cast<std::size_t>(bpp) ? cur[i - bpp] : 0;
    const int b = prev[i];
    const int c = i >= static_cast<std::size_t>(bpp) ? prev[i - bpp] : 0;
    int predictor = 0;
    switch (type) {
      case 1:
        predictor = a;
        break;
      case 2:
        predictor = b;
        break;
      case 3:
        predictor = (a + b) / 2;
        break;
      case 4:
        predictor = paeth(a, b, c);
        break;
      default:
        break;
    }
    o[i] = static_cast<unsigned char>(cur[i] - predictor);
  }
}

std::size_t cost(const unsigned char* row, std::size_t n) {
  std::size_t sum = 0;
  for (std::size_t i = 1; i <= n; ++i) sum += row[i] < 128 ? row[i] : 256 - row[i];
  return sum;
}

struct CompressorDeleter {
  void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

// One compressor per thread and level: allocating one costs more than
// compressing a small plot.
libdeflate_compressor* compressor(int level) {
  thread_local std::unique_ptr<libdeflate_compressor, CompressorDeleter> held;
  thread_local int held_level = -1;
  if (!held || held_level != level) {
    held.reset(libdeflate_alloc_compressor(level));
    held_level = level;
    if (!held)
      throw Error(ExitCode::Internal, "PNG encoder: libdeflate has no level " + std::to_string(level));
  }
  return held.get();
}

}  // namespace

std::vector<unsigned char> encode_png(const std::uint8_t* pixels, int width, int height, int channels,
                                      const PngOptions& options) {
  if (width <= 0 || height <= 0 || channels < 1 || channels > 4 || width > (1 << 24) || height > (1 << 24))
    throw Error(ExitCode::Internal, "PNG encoder: cannot encode " + std::to_string(width) + "x" +
                                        std::to_string(height) + "x" + std::to_string(channels));
  const std::size_t row_bytes = static_cast<std::size_t>(width) * channels;
  std::vector<unsigned char> filtered((row_bytes + 1) * height);
  const std::vector<std::uint8_t> zeros(row_bytes, 0);
  std::vector<unsigned char> trial(options.filter == PngFilter::Adaptive ? 5 * (row_bytes + 1) : 0);
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* cur = pixels + static_cast<std::size_t>(y) * row_bytes;
    const std::uint8_t* prev = y > 0 ? cur - row_bytes : zeros.data();
    unsigned char* out = &filtered[static_cast<std::size_t>(y) * (row_bytes + 1)];
    if (options.filter != PngFilter::Adaptive) {
      filter_row(static_cast<int>(options.filter), cur, prev, row_bytes, channels, out);
      continue;
    }
    int best = 0;
    std::size_t best_cost = SIZE_MAX;
    for (int type = 0; type < 5; ++type) {
      unsigned char* t = &trial[type * (row_bytes + 1)];
      filter_row(type, cur, prev, row_bytes, channels, t);
      const std::size_t c = cost(t, row_bytes);
      if (c < best_cost) best = type, best_cost = c;
    }
    std::memcpy(out, &trial[best * (row_bytes + 1)], row_bytes + 1);
  }

  libdeflate_compressor* z = compressor(options.level);
  std::vector<unsigned char> idat(libdeflate_zlib_compress_bound(z, filtered.size()));
  const std::size_t zsize =
      libdeflate_zlib_compress(z, filtered.data(), filtered.size(), idat.data(), idat.size());
  if (zsize == 0) throw Error(ExitCode::Internal, "PNG encoder: compression failed");

  std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  png.reserve(zsize + 256);
  static const unsigned char kColourType[5] = {0, 0, 4, 2, 6};  // by channel count
  unsigned char ihdr[13];
  const std::uint32_t wh[2] = {static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height)};
  for (int i = 0; i < 2; ++i)
    for (int b = 0; b < 4; ++b) ihdr[4 * i + b] = static_cast<unsigned char>(wh[i] >> (24 - 8 * b));
  ihdr[8] = 8;  // bit depth
  ihdr[9] = kColourType[channels];
  ihdr[10] = ihdr[11] = ihdr[12] = 0;  // deflate, adaptive filtering, no interlace
  chunk(png, "IHDR", ihdr, sizeof ihdr);
  if (options.srgb) {
    // As libpng's png_set_sRGB_gAMA_and_cHRM writes them (gamma 1/2.2,
    // absolute colorimetric intent, the sRGB primaries and D65 white).
    static const unsigned char gama[4] = {0x00, 0x00, 0xb1, 0x8f};
    static const unsigned char srgb[1] = {3};
    static const unsigned char chrm[32] = {0x00, 0x00, 0x7a, 0x26, 0x00, 0x00, 0x80, 0x84, 0x00, 0x00, 0xfa,
                                           0x00, 0x00, 0x00, 0x80, 0xe8, 0x00, 0x00, 0x75, 0x30, 0x00, 0x00,
                                           0xea, 0x60, 0x00, 0x00, 0x3a, 0x98, 0x00, 0x00, 0x17, 0x70};
    chunk(png, "gAMA", gama, sizeof gama);
    chunk(png, "sRGB", srgb, sizeof srgb);
    chunk(png, "cHRM", chrm, sizeof chrm);
    static const char text[] = "oiio:ColorSpace\0sRGB";
    chunk(png, "tEXt", reinterpret_cast<const unsigned char*>(text), sizeof text - 1);
  }
  chunk(png, "IDAT", idat.data(), zsize);
  chunk(png, "IEND", nullptr, 0);
  return png;
}

}  // namespace pathcast::image
