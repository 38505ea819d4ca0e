// image::Raster and its half decoding (image/raster.h).
#include "image/raster.h"

#include <Imath/half.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace pathcast::image {
namespace {

TEST(HalfToFloat, EveryHalfIsImathsValueBitForBit) {
  for (std::uint32_t bits = 0; bits <= 0xffffu; ++bits) {
    Imath::half h;
    h.setBits(static_cast<std::uint16_t>(bits));
    const float want = static_cast<float>(h), got = half_to_float(static_cast<std::uint16_t>(bits));
    if (std::isnan(want)) {
      ASSERT_TRUE(std::isnan(got)) << bits;
      continue;
    }
    std::uint32_t a, b;
    std::memcpy(&a, &want, 4);
    std::memcpy(&b, &got, 4);
    ASSERT_EQ(a, b) << "half bits " << bits;
  }
}

TEST(Raster, StartsZeroAndReadsEachTypeAsFloat) {
  Raster u8(3, 2, 4, PixelType::UInt8), f(3, 2, 3, PixelType::Float), h(3, 2, 3, PixelType::Half);
  EXPECT_EQ(u8.row_bytes(), 12u);
  EXPECT_EQ(f.row_bytes(), 36u);
  EXPECT_EQ(h.pixel_bytes(), 6u);
  EXPECT_EQ(u8.get(2, 1, 3), 0.0f);
  u8.pixel(2, 1)[3] = 255;
  u8.pixel(1, 0)[0] = 51;
  EXPECT_EQ(u8.get(2, 1, 3), 1.0f);
  EXPECT_EQ(u8.get(1, 0, 0), 51 / 255.0f);
  const float v = 0.123f;
  std::memcpy(f.pixel(2, 1) + 8, &v, 4);
  EXPECT_EQ(f.get(2, 1, 2), v);
  const std::uint16_t half_one_and_a_half = 0x3e00;
  std::memcpy(h.pixel(0, 1) + 2, &half_one_and_a_half, 2);
  EXPECT_EQ(h.get(0, 1, 1), 1.5f);
  EXPECT_EQ(h.get(0, 1, 0), 0.0f);
}

}  // namespace
}  // namespace pathcast::image
