// PNG encoding (docs/outputs.md#png), our own on libdeflate: every PNG
// pathcast writes — frames, plots, composed comparison frames — comes from
// here, so writing one never loads an image library. 8-bit grey, grey +
// alpha, RGB or RGBA; no time stamp or other varying chunk, so the same
// pixels are the same bytes.
#pragma once

#include <cstdint>
#include <vector>

namespace pathcast::image {

// The filter of each scan line (PNG's filter types 0–4; Adaptive picks, per
// row, the one whose bytes have the smallest sum of magnitudes, as libpng does).
enum class PngFilter { None, Sub, Up, Average, Paeth, Adaptive };

// Chosen by measurement on a 720p shaded atrium frame as rendered by default
// (denoised; BENCHMARKS.md#png-encoding): "up" at level 1 is both the fastest
// and the smallest of the level-1 choices.
inline constexpr int kPngLevel = 1;
inline constexpr PngFilter kPngFilter = PngFilter::Up;

struct PngOptions {
  int level = kPngLevel;  // libdeflate's 0–12
  PngFilter filter = kPngFilter;
  // Tag the pixels as sRGB: the sRGB, gAMA and cHRM chunks and the text
  // "oiio:ColorSpace" = "sRGB" that OpenImageIO wrote for the frames before.
  bool srgb = false;
};

// The file's bytes for `width` × `height` pixels of `channels` (1–4) bytes
// each, rows top to bottom. Throws Error(Internal) on a bad size.
std::vector<unsigned char> encode_png(const std::uint8_t* pixels, int width, int height, int channels,
                                      const PngOptions& options = {});

}  // namespace pathcast::image
