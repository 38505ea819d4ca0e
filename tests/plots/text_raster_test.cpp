// Text masks from the font file, the ASCII fallback for OIIO 2.4's UTF-8
// decoding, and the errors of a missing font.
#include "plot/text_raster.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "base/error.h"

namespace pathcast::plot {
namespace {

TEST(TextRaster, AsciiFallbackSpellsSymbolsOut) {
  EXPECT_EQ(ascii_fallback("plain text 123"), "plain text 123");
  EXPECT_EQ(ascii_fallback("|ω| (rad/s)"), "|omega| (rad/s)");
  EXPECT_EQ(ascii_fallback("|α| (rad/s²)"), "|alpha| (rad/s^2)");
  EXPECT_EQ(ascii_fallback("down −Y"), "down -Y");
  EXPECT_EQ(ascii_fallback("Ω"), "Omega");
  EXPECT_EQ(ascii_fallback("日"), "?");
  EXPECT_EQ(ascii_fallback("a\xC3"), "a?") << "truncated sequence";
  EXPECT_EQ(ascii_fallback("\xFF"
                           "b"),
            "?b")
      << "invalid lead byte";
  EXPECT_EQ(ascii_fallback("\xCF"
                           "b"),
            "?b")
      << "missing continuation byte";
}

TEST(TextRaster, MaskHasInkNearTheBaselineOrigin) {
  const Font font;
  const TextMask m = font.mask("Hg", 20);
  ASSERT_GT(m.width, 10);
  ASSERT_GT(m.height, 15);
  float above = 0, below = 0;
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) (y < m.origin_y ? above : below) += m.at(x, y);
  EXPECT_GT(above, 20.0f) << "H stands on the baseline";
  EXPECT_GT(below, 2.0f) << "g descends below it";
  EXPECT_LE(*std::max_element(m.coverage.begin(), m.coverage.end()), 1.0f);
  EXPECT_NEAR(font.width("Hg", 20), m.width - m.origin_x - 1, 1.0);
  EXPECT_GT(font.width("wide text", 20), font.width("wide", 20));
  EXPECT_EQ(font.width("", 20), 0.0);
  EXPECT_EQ(font.width("|ω|", 14), font.width("|omega|", 14)) << "measured as drawn";
}

TEST(TextRaster, RotationTurnsTheMaskAQuarterCounterClockwise) {
  const Font font;
  const TextMask m = font.mask("Ab", 16);
  const TextMask r = rotated_ccw(m);
  ASSERT_EQ(r.width, m.height);
  ASSERT_EQ(r.height, m.width);
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) ASSERT_EQ(r.at(y, m.width - 1 - x), m.at(x, y));
  EXPECT_EQ(r.origin_x, m.origin_y);
  EXPECT_EQ(r.origin_y, m.width - 1 - m.origin_x);
}

TEST(TextRaster, MissingOrBadFontIsANoInputErrorNamingThePath) {
  try {
    Font f("/nonexistent/font.ttf");
    FAIL() << "accepted a missing font";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::NoInput);
    EXPECT_EQ(e.where().file, "/nonexistent/font.ttf");
  }
  try {
    Font f(PATHCAST_SOURCE_DIR "/CMakeLists.txt");
    FAIL() << "accepted a text file as a font";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::NoInput);
  }
}

}  // namespace
}  // namespace pathcast::plot
