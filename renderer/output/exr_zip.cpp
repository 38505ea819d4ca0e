#include "output/exr_zip.h"

#include <libdeflate.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <memory>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "base/error.h"

namespace pathcast::output {

namespace {

struct CompressorDeleter {
  void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

// One scan line of a channel, in file order (x86 is little endian, as EXR is).
template <int Bytes>
unsigned char* pack_line(const ExrChannelSource& c, int y, int width, unsigned char* out) {
  const unsigned char* p = c.base + static_cast<std::size_t>(y) * c.y_stride;
  for (int x = 0; x < width; ++x, p += c.x_stride, out += Bytes) std::memcpy(out, p, Bytes);
  return out;
}

// OpenEXR's reordering: even bytes to the first half of `out`, odd bytes
// to the second (16 + 16 at a time with SSE2).
void split_bytes(const unsigned char* in, std::size_t n, unsigned char* out) {
  unsigned char* t1 = out;
  unsigned char* t2 = out + (n + 1) / 2;
  std::size_t i = 0;
#if defined(__SSE2__)
  const __m128i low = _mm_set1_epi16(0x00ff);
  for (; i + 32 <= n; i += 32, t1 += 16, t2 += 16) {
    const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + i));
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + i + 16));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(t1),
                     _mm_packus_epi16(_mm_and_si128(a, low), _mm_and_si128(b, low)));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(t2),
                     _mm_packus_epi16(_mm_srli_epi16(a, 8), _mm_srli_epi16(b, 8)));
  }
#endif
  for (; i + 1 < n; i += 2) *t1++ = in[i], *t2++ = in[i + 1];
  if (i < n) *t1 = in[i];
}

// OpenEXR's predictor: each byte becomes its difference to the previous
// one, plus 128 (mod 256); the first stays.
void predict(const unsigned char* s, std::size_t n, unsigned char* out) {
  out[0] = s[0];
  std::size_t k = 1;
#if defined(__SSE2__)
  const __m128i bias = _mm_set1_epi8(static_cast<char>(128));
  for (; k + 16 <= n; k += 16) {
    const __m128i cur = _mm_loadu_si128(reinterpret_cast<const __m128i*>(s + k));
    const __m128i prev = _mm_loadu_si128(reinterpret_cast<const __m128i*>(s + k - 1));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + k), _mm_add_epi8(_mm_sub_epi8(cur, prev), bias));
  }
#endif
  for (; k < n; ++k) out[k] = static_cast<unsigned char>(s[k] - s[k - 1] + 128);
}

void put_u32(std::vector<unsigned char>& out, std::uint32_t v) {
  const unsigned char b[4] = {static_cast<unsigned char>(v), static_cast<unsigned char>(v >> 8),
                              static_cast<unsigned char>(v >> 16), static_cast<unsigned char>(v >> 24)};
  out.insert(out.end(), b, b + 4);
}

}  // namespace

void append_zip_chunks(const std::vector<ExrChannelSource>& channels, int width, int height,
                       int lines_per_block, int level, std::vector<unsigned char>& out,
                       std::vector<std::uint64_t>& offsets) {
  static_assert(std::endian::native == std::endian::little, "EXR pixel data is little endian");
  std::size_t line_bytes = 0;
  for (const ExrChannelSource& c : channels) line_bytes += static_cast<std::size_t>(width) * c.bytes;
  const std::size_t block_bytes = line_bytes * static_cast<std::size_t>(lines_per_block);
  std::vector<unsigned char> packed(block_bytes), split(block_bytes), predicted(block_bytes);
  std::vector<unsigned char> deflated(libdeflate_zlib_compress_bound(nullptr, block_bytes));
  const std::unique_ptr<libdeflate_compressor, CompressorDeleter> compressor(
      libdeflate_alloc_compressor(level));
  if (!compressor)
    throw Error(ExitCode::Internal, "libdeflate: no compressor at level " + std::to_string(level));

  offsets.clear();
  for (int y0 = 0; y0 < height; y0 += lines_per_block) {
    const int y1 = std::min(height, y0 + lines_per_block);
    unsigned char* p = packed.data();
    for (int y = y0; y < y1; ++y)
      for (const ExrChannelSource& c : channels)
        p = c.bytes == 2 ? pack_line<2>(c, y, width, p) : pack_line<4>(c, y, width, p);
    const std::size_t n = static_cast<std::size_t>(p - packed.data());
    // The transform OpenEXR's ZipCompressor applies before deflating.
    split_bytes(packed.data(), n, split.data());
    predict(split.data(), n, predicted.data());
    const std::size_t z =
        libdeflate_zlib_compress(compressor.get(), predicted.data(), n, deflated.data(), n - 1);

    offsets.push_back(out.size());
    put_u32(out, static_cast<std::uint32_t>(y0));
    // Not smaller deflated (0 = did not fit in n - 1 bytes): stored raw.
    const unsigned char* data = z != 0 ? deflated.data() : packed.data();
    const std::size_t size = z != 0 ? z : n;
    put_u32(out, static_cast<std::uint32_t>(size));
    out.insert(out.end(), data, data + size);
  }
}

}  // namespace pathcast::output
