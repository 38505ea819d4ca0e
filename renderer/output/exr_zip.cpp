#include "output/exr_zip.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <memory>
#include <string>

#include <libdeflate.h>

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

void put_u32(std::vector<unsigned char>& out, std::uint32_t v) {
  const unsigned char b[4] = {static_cast<unsigned char>(v), static_cast<unsigned char>(v >> 8),
                              static_cast<unsigned char>(v >> 16), static_cast<unsigned char>(v >> 24)};
  out.insert(out.end(), b, b + 4);
}

}  // namespace

void append_zip_chunks(const std::vector<ExrChannelSource>& channels, int width, int height, int lines_per_block,
                       int level, std::vector<unsigned char>& out, std::vector<std::uint64_t>& offsets) {
  static_assert(std::endian::native == std::endian::little, "EXR pixel data is little endian");
  std::size_t line_bytes = 0;
  for (const ExrChannelSource& c : channels) line_bytes += static_cast<std::size_t>(width) * c.bytes;
  const std::size_t block_bytes = line_bytes * static_cast<std::size_t>(lines_per_block);
  std::vector<unsigned char> packed(block_bytes), split(block_bytes);
  std::vector<unsigned char> deflated(libdeflate_zlib_compress_bound(nullptr, block_bytes));
  const std::unique_ptr<libdeflate_compressor, CompressorDeleter> compressor(libdeflate_alloc_compressor(level));
  if (!compressor) throw Error(ExitCode::Internal, "libdeflate: no compressor at level " + std::to_string(level));

  offsets.clear();
  for (int y0 = 0; y0 < height; y0 += lines_per_block) {
    const int y1 = std::min(height, y0 + lines_per_block);
    unsigned char* p = packed.data();
    for (int y = y0; y < y1; ++y)
      for (const ExrChannelSource& c : channels)
        p = c.bytes == 2 ? pack_line<2>(c, y, width, p) : pack_line<4>(c, y, width, p);
    const std::size_t n = static_cast<std::size_t>(p - packed.data());
    // Even bytes to the first half, odd to the second, then each byte
    // replaced by its difference to the previous one (+128), as OpenEXR's
    // ZipCompressor does before deflating.
    unsigned char* t1 = split.data();
    unsigned char* t2 = split.data() + (n + 1) / 2;
    for (std::size_t i = 0; i + 1 < n; i += 2) *t1++ = packed[i], *t2++ = packed[i + 1];
    if (n % 2 != 0) *t1 = packed[n - 1];
    for (std::size_t i = n - 1; i > 0; --i) split[i] = static_cast<unsigned char>(split[i] - split[i - 1] + 128);
    const std::size_t z = libdeflate_zlib_compress(compressor.get(), split.data(), n, deflated.data(), n - 1);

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
