// The OpenEXR writer against the OIIO writer it replaced: every
// channel decodes bit for bit the same, and the header carries the same
// attributes with the same types and values. Also the bulk half conversion.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/half.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <xmmintrin.h>

#include <cstring>
#include <limits>
#include <string>

#include "../render/render_helpers.h"
#include "exr_oiio_reference.h"
#include "output/exr_writer.h"
#include "output/frame_writer.h"
#include "output/half_convert.h"
#include "output_test_util.h"
#include "scene/atrium.h"

namespace pathcast {
namespace {

struct Decoded {
  OIIO::ImageSpec spec;
  std::vector<unsigned char> pixels;  // every channel in its stored type
};

Decoded decode(std::vector<unsigned char> bytes) {
  OIIO::Filesystem::IOMemReader reader(bytes.data(), bytes.size());
  OIIO::ImageSpec config;
  void* proxy = &reader;
  config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
  auto in = OIIO::ImageInput::open("frame.exr", &config);
  EXPECT_TRUE(in) << OIIO::geterror();
  Decoded d;
  if (!in) return d;
  d.spec = in->spec();
  d.pixels.resize(d.spec.image_bytes(true));
  EXPECT_TRUE(in->read_image(0, 0, 0, d.spec.nchannels, OIIO::TypeDesc::UNKNOWN, d.pixels.data()))
      << in->geterror();
  return d;
}

// The new file against the old: channels, their types, every pixel byte,
// and every header attribute (name, type, value as OIIO reports it).
// Every AOV set: the default (Z), all, none.
void expect_same_file_content(const render::Film& film, const output::FrameMetadata& meta,
                              scene::AovSet aovs) {
  output::ExrEncoding encoding;
  encoding.aovs = aovs;
  const Decoded a = decode(output::encode_exr_oiio(film, meta, aovs));
  const Decoded b = decode(output::encode_exr(film, meta, encoding));
  ASSERT_EQ(a.spec.nchannels, 4 + (aovs.z ? 1 : 0) + (aovs.normal ? 3 : 0) + (aovs.albedo ? 3 : 0));
  ASSERT_EQ(b.spec.width, a.spec.width);
  ASSERT_EQ(b.spec.height, a.spec.height);
  ASSERT_EQ(b.spec.channelnames, a.spec.channelnames);
  for (int c = 0; c < a.spec.nchannels; ++c) EXPECT_EQ(b.spec.channelformat(c), a.spec.channelformat(c)) << c;
  ASSERT_EQ(b.pixels.size(), a.pixels.size());
  EXPECT_TRUE(b.pixels == a.pixels) << "decoded pixels differ";
  ASSERT_EQ(b.spec.extra_attribs.size(), a.spec.extra_attribs.size());
  for (const OIIO::ParamValue& p : a.spec.extra_attribs) {
    const OIIO::ParamValue* q = b.spec.find_attribute(p.name());
    ASSERT_TRUE(q) << "missing attribute " << p.name();
    EXPECT_EQ(q->type(), p.type()) << p.name();
    EXPECT_EQ(a.spec.metadata_val(p, true), b.spec.metadata_val(*q, true)) << p.name();
  }
}

void expect_same_file_content(const render::Film& film, const output::FrameMetadata& meta) {
  for (const scene::AovSet aovs : {scene::AovSet{}, scene::AovSet::all(), scene::AovSet::none()}) {
    SCOPED_TRACE(scene::to_string(aovs));
    expect_same_file_content(film, meta, aovs);
  }
}

TEST(ExrOpenExr, RealShadedFrameDecodesAsTheOiioWritersFrame) {
  scene::SceneGeometry g;
  g.meshes = scene::generate_atrium(10'000, 1);
  const render::EmbreeScene scene(g, {}, {});
  const glm::dvec3 eye(0.3, 1.6, 7.0);
  const path::Pose pose =
      render::testing::pose_at(eye, render::testing::look_at(eye, {0.0, 2.5, -6.0}), 60.0);
  render::Film film;
  render::render_frame(scene, {pose, 3}, render::testing::settings(96, 54, scene::Integrator::Shaded), film);
  expect_same_file_content(film, output::make_frame_metadata(3, pose, "squad", "bezier", "0.1.0"));
}

TEST(ExrOpenExr, EdgeValuesDecodeAsTheOiioWritersFrame) {
  render::Film film = testing::make_film(37, 21);  // sky with +inf Z, G above 1
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const float values[] = {65504.0f, 65519.0f, 65520.0f, 1e9f,     -1e9f,  inf,     -inf,    nan,
                          -0.0f,    1e-7f,    3e-8f,    2.98e-8f, 1e-40f, -1e-40f, 6.1e-5f, 0.33333334f};
  for (std::size_t i = 0; i < std::size(values); ++i) {
    film.rgba[4 * i + (i % 4)] = values[i];
    film.depth[i + 40] = values[i];
    film.normal[3 * i + 100] = values[i];
    film.albedo[3 * i + 200] = values[i];
  }
  expect_same_file_content(film, testing::test_metadata(11));
}

TEST(ExrOpenExr, HeaderHasNoStampAndIsTheSameEveryTime) {
  const render::Film film = testing::make_film(20, 16);
  const auto a = output::encode_exr(film, testing::test_metadata(5));
  EXPECT_EQ(output::encode_exr(film, testing::test_metadata(5)), a);
  const Decoded d = decode(a);
  EXPECT_EQ(d.spec.get_string_attribute("compression"), "zip");
  EXPECT_EQ(d.spec.get_string_attribute("DateTime"), "");  // the empty capDate, as before
  EXPECT_EQ(d.spec.get_int_attribute("pathcast:frame"), 5);
}

TEST(ExrOpenExr, EveryLosslessCompressionRoundTrips) {
  // (the default is ZIP deflated by libdeflate; each must decode alike)
  const render::Film film = testing::make_film(33, 35);  // 35 rows: a partial last ZIP block
  output::ExrEncoding all;
  all.aovs = scene::AovSet::all();
  const Decoded want = decode(output::encode_exr(film, testing::test_metadata(), all));
  using C = output::ExrCompression;
  for (C c : {C::None, C::Rle, C::Zips, C::Zip, C::Piz})
    for (int threads : {0, 2})
      for (bool libdeflate : {true, false}) {
        const output::ExrEncoding e{c, 4, threads, libdeflate, scene::AovSet::all()};
        const Decoded got = decode(output::encode_exr_openexr(film, testing::test_metadata(), e));
        EXPECT_TRUE(got.pixels == want.pixels)
            << static_cast<int>(c) << " threads " << threads << " " << libdeflate;
      }
  // libdeflate and OpenEXR's zlib: different deflate streams, the same image.
  const output::ExrEncoding zlib{C::Zip, 1, 0, false, {}};
  EXPECT_NE(output::encode_exr_openexr(film, testing::test_metadata(), zlib),
            output::encode_exr(film, testing::test_metadata()));
}

// DWAA (offered for size, docs/aovs.md): lossy for the half channels whose
// names end in R, G, B or Y (OpenEXR takes Y for luminance, so N.Y too);
// A, Z, N.X and N.Z come back bit for bit.
TEST(ExrOpenExr, DwaaIsLossyOnlyForColourAndLuminanceNamedChannels) {
  const render::Film film = testing::make_film(64, 40);
  output::ExrEncoding zip, dwaa;
  zip.aovs = dwaa.aovs = scene::AovSet::all();
  dwaa.compression = output::ExrCompression::Dwaa;
  auto read = [&film](const std::vector<unsigned char>& bytes) {
    std::vector<unsigned char> copy = bytes;
    OIIO::Filesystem::IOMemReader reader(copy.data(), copy.size());
    OIIO::ImageSpec config;
    void* proxy = &reader;
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    auto in = OIIO::ImageInput::open("frame.exr", &config);
    EXPECT_TRUE(in) << OIIO::geterror();
    std::pair<OIIO::ImageSpec, std::vector<float>> out;
    if (!in) return out;
    out.first = in->spec();
    out.second.resize(film.pixel_count() * static_cast<std::size_t>(out.first.nchannels));
    EXPECT_TRUE(in->read_image(0, 0, 0, out.first.nchannels, OIIO::TypeDesc::FLOAT, out.second.data()));
    return out;
  };
  const auto [zs, zp] = read(output::encode_exr(film, testing::test_metadata(), zip));
  const auto [ds, dp] = read(output::encode_exr(film, testing::test_metadata(), dwaa));
  EXPECT_EQ(ds.get_string_attribute("compression").substr(0, 4), "dwaa");
  ASSERT_EQ(ds.channelnames, zs.channelnames);
  const int nc = zs.nchannels;
  for (const char* name : {"A", "Z", "N.X", "N.Z"}) {
    const int c = zs.channelindex(name);
    for (std::size_t i = 0; i < film.pixel_count(); ++i)
      ASSERT_EQ(std::memcmp(&dp[i * nc + c], &zp[i * nc + c], sizeof(float)), 0) << name << " " << i;
  }
  for (const char* name : {"R", "N.Y", "albedo.G"}) {
    const int c = zs.channelindex(name);
    for (std::size_t i = 0; i < film.pixel_count(); ++i)
      ASSERT_NEAR(dp[i * nc + c], zp[i * nc + c], 0.05) << name << " " << i;
  }
}

TEST(ExrOpenExr, IncompressibleBlocksAreStoredRaw) {
  // Noise does not deflate: such blocks go in raw, as OpenEXR stores them.
  render::Film film = testing::make_film(16, 40);
  std::uint32_t h = 1;
  for (float& v : film.depth) v = static_cast<float>((h = h * 1664525u + 1013904223u) >> 8);
  for (float& v : film.normal) v = static_cast<float>((h = h * 1664525u + 1013904223u) >> 8);
  for (float& v : film.albedo) v = static_cast<float>((h = h * 1664525u + 1013904223u) >> 8);
  expect_same_file_content(film, testing::test_metadata());
}

// Floats whose half rounding is hard: for every sign/exponent/top-mantissa
// pattern, the low bits at and around the round-to-nearest-even tie, plus
// every NaN payload class (quiet and signalling).
std::vector<float> hard_floats() {
  std::vector<float> v;
  const std::uint32_t lows[] = {0x0000, 0x0001, 0x0fff, 0x1000, 0x1001, 0x1fff};
  for (std::uint32_t high = 0; high < (1u << 19); ++high)
    for (std::uint32_t low : lows) {
      const std::uint32_t bits = (high << 13) | low;
      float f;
      std::memcpy(&f, &bits, sizeof f);
      v.push_back(f);
    }
  return v;
}

void expect_halves_match_imath(const std::vector<float>& in) {
  std::vector<std::uint16_t> fast(in.size()), portable(in.size());
  output::floats_to_halves(in.data(), fast.data(), in.size());
  output::floats_to_halves_portable(in.data(), portable.data(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    // The old writer's conversion: OIIO's (Imath's) half of min(v, 65504).
    const std::uint16_t want = half(std::min(in[i], 65504.0f)).bits();
    ASSERT_EQ(portable[i], want) << std::hexfloat << in[i];
    ASSERT_EQ(fast[i], want) << std::hexfloat << in[i];
  }
}

TEST(HalfConvert, BulkConversionIsImathsRoundToNearestEvenForHardValues) {
  std::vector<float> in = hard_floats();
  in.push_back(1.0f);  // an odd tail after the 8-wide groups
  expect_halves_match_imath(in);
}

TEST(HalfConvert, SameBitsWithFlushToZeroAndDenormalsAreZero) {
  // Render threads run with FTZ/DAZ; a writer thread might inherit them.
  const unsigned int saved = _mm_getcsr();
  _mm_setcsr(saved | 0x8040u);
  expect_halves_match_imath(hard_floats());
  const unsigned int inside = _mm_getcsr();
  _mm_setcsr(saved);
  EXPECT_EQ(inside & 0x8040u, 0x8040u) << "the conversion must restore the caller's MXCSR";
}

}  // namespace
}  // namespace pathcast
