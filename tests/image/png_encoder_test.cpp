// The PNG encoder (image/png_encoder.h; docs/outputs.md#png): whatever the
// channel count, filter and level, OpenImageIO (libpng) decodes exactly the
// pixels given; the chunks are the ones documented, and nothing varies.
#include "image/png_encoder.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "base/error.h"

namespace pathcast::image {
namespace {

struct Decoded {
  int width = 0, height = 0, channels = 0;
  std::string format, colour_space;
  std::vector<std::uint8_t> pixels;
};

Decoded decode(const std::vector<unsigned char>& png) {
  OIIO::Filesystem::IOMemReader reader(png.data(), png.size());
  OIIO::ImageSpec config;
  void* proxy = &reader;
  config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
  config.attribute("oiio:UnassociatedAlpha", 1);  // the file's values, not premultiplied by alpha
  auto in = OIIO::ImageInput::open("memory.png", &config);
  Decoded d;
  if (!in) {
    ADD_FAILURE() << OIIO::geterror();
    return d;
  }
  const OIIO::ImageSpec& s = in->spec();
  d.width = s.width, d.height = s.height, d.channels = s.nchannels;
  d.format = s.format.c_str();
  d.colour_space = s.get_string_attribute("oiio:ColorSpace");
  d.pixels.resize(static_cast<std::size_t>(s.width) * s.height * s.nchannels);
  EXPECT_TRUE(in->read_image(0, 0, 0, s.nchannels, OIIO::TypeDesc::UINT8, d.pixels.data())) << in->geterror();
  return d;
}

// Pixels with structure (gradients, so the filters matter) and noise (so
// every byte matters).
std::vector<std::uint8_t> test_pixels(int w, int h, int channels, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::uint8_t> p(static_cast<std::size_t>(w) * h * channels);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c)
        p[(static_cast<std::size_t>(y) * w + x) * channels + c] =
            static_cast<std::uint8_t>((x * 3 + y * 5 + c * 40) % 256 ^ (rng() % 8 == 0 ? rng() & 0xff : 0));
  return p;
}

struct Chunk {
  std::string type;
  std::string data;
};

std::vector<Chunk> chunks(const std::vector<unsigned char>& b) {
  std::vector<Chunk> out;
  for (std::size_t i = 8; i + 12 <= b.size();) {
    const std::size_t n =
        (std::size_t(b[i]) << 24) | (std::size_t(b[i + 1]) << 16) | (std::size_t(b[i + 2]) << 8) | b[i + 3];
    out.push_back({std::string(b.begin() + i + 4, b.begin() + i + 8),
                   std::string(b.begin() + i + 8, b.begin() + i + 8 + n)});
    i += 12 + n;
  }
  return out;
}

TEST(PngEncoder, EveryChannelCountFilterAndLevelDecodesToThePixelsGiven) {
  const PngFilter filters[] = {PngFilter::None,    PngFilter::Sub,   PngFilter::Up,
                               PngFilter::Average, PngFilter::Paeth, PngFilter::Adaptive};
  for (int channels = 1; channels <= 4; ++channels)
    for (PngFilter filter : filters)
      for (int level : {0, 1, 6, 12}) {
        // Odd sizes: rows not a multiple of anything, a one-pixel-wide image.
        for (const auto [w, h] : {std::pair{37, 23}, std::pair{1, 5}}) {
          const std::vector<std::uint8_t> px = test_pixels(w, h, channels, 7u * channels + level);
          PngOptions o;
          o.filter = filter;
          o.level = level;
          const Decoded d = decode(encode_png(px.data(), w, h, channels, o));
          const std::string what = "channels " + std::to_string(channels) + " filter " +
                                   std::to_string(static_cast<int>(filter)) + " level " +
                                   std::to_string(level);
          ASSERT_EQ(d.width, w) << what;
          ASSERT_EQ(d.height, h) << what;
          ASSERT_EQ(d.channels, channels) << what;
          EXPECT_EQ(d.format, "uint8") << what;
          ASSERT_EQ(d.pixels, px) << what;
        }
      }
}

TEST(PngEncoder, FiltersAndLevelsChangeTheBytesNotThePixels) {
  const std::vector<std::uint8_t> px = test_pixels(64, 48, 3, 1);
  PngOptions none, paeth;
  none.filter = PngFilter::None;
  paeth.filter = PngFilter::Paeth;
  const std::vector<unsigned char> a = encode_png(px.data(), 64, 48, 3, none);
  const std::vector<unsigned char> b = encode_png(px.data(), 64, 48, 3, paeth);
  EXPECT_NE(a, b);
  EXPECT_EQ(decode(a).pixels, decode(b).pixels);
  // The same input is the same bytes (no time stamp, nothing varies).
  EXPECT_EQ(encode_png(px.data(), 64, 48, 3, paeth), b);
}

TEST(PngEncoder, SrgbTagIsTheChunksOiioWroteAndReadsBackAsSrgb) {
  const std::vector<std::uint8_t> px = test_pixels(8, 4, 3, 2);
  PngOptions o;
  o.srgb = true;
  const std::vector<unsigned char> png = encode_png(px.data(), 8, 4, 3, o);
  std::vector<std::string> types;
  for (const Chunk& c : chunks(png)) types.push_back(c.type);
  EXPECT_EQ(types, (std::vector<std::string>{"IHDR", "gAMA", "sRGB", "cHRM", "tEXt", "IDAT", "IEND"}));
  const std::vector<Chunk> all = chunks(png);
  EXPECT_EQ(all[1].data, std::string("\x00\x00\xb1\x8f", 4));  // gamma 1/2.2 as 45455
  EXPECT_EQ(all[4].data, std::string("oiio:ColorSpace\0sRGB", 20));
  EXPECT_EQ(decode(png).colour_space, "sRGB");
  // Untagged: no colour chunks at all.
  std::vector<std::string> plain;
  for (const Chunk& c : chunks(encode_png(px.data(), 8, 4, 3))) plain.push_back(c.type);
  EXPECT_EQ(plain, (std::vector<std::string>{"IHDR", "IDAT", "IEND"}));
}

TEST(PngEncoder, HeaderSaysEightBitsAndTheColourTypeOfTheChannels) {
  const int colour_type[5] = {-1, 0, 4, 2, 6};
  for (int channels = 1; channels <= 4; ++channels) {
    const std::vector<std::uint8_t> px = test_pixels(3, 2, channels, 3);
    const Chunk ihdr = chunks(encode_png(px.data(), 3, 2, channels)).front();
    ASSERT_EQ(ihdr.type, "IHDR");
    ASSERT_EQ(ihdr.data.size(), 13u);
    EXPECT_EQ(ihdr.data.substr(0, 8), std::string("\0\0\0\3\0\0\0\2", 8));
    EXPECT_EQ(static_cast<int>(ihdr.data[8]), 8);
    EXPECT_EQ(static_cast<int>(ihdr.data[9]), colour_type[channels]);
  }
}

TEST(PngEncoder, BadSizesAreInternalErrors) {
  const std::uint8_t px[4] = {};
  for (const auto [w, h, c] :
       {std::tuple{0, 1, 3}, std::tuple{1, 0, 3}, std::tuple{1, 1, 0}, std::tuple{1, 1, 5}}) {
    try {
      (void)encode_png(px, w, h, c);
      ADD_FAILURE() << "accepted " << w << "x" << h << "x" << c;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::Internal);
    }
  }
}

}  // namespace
}  // namespace pathcast::image
