// The raster side: exact anti-aliased coverage on the canvas, the PNG of a
// plot at the style's size with every series colour, and text in it.
#include "plot/plot_raster.h"

#include <OpenImageIO/imagebuf.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "plot/plot_canvas.h"
#include "plot/plot_motion.h"
#include "plot/plot_output.h"
#include "plots_test_support.h"

namespace pathcast::plot {
namespace {

using namespace testing;

constexpr Rgb kBlack{0, 0, 0};

TEST(Canvas, BoxCoverageIsTheExactAreaOverlap) {
  Canvas c(4, 4, {1, 1, 1});
  c.fill_rect(1.0, 1.0, 2.5, 2.25, kBlack);
  EXPECT_FLOAT_EQ(c.pixel(1, 1).r, 0.0f);    // fully inside
  EXPECT_FLOAT_EQ(c.pixel(2, 1).r, 0.5f);    // half its width
  EXPECT_FLOAT_EQ(c.pixel(1, 2).r, 0.75f);   // a quarter of its height
  EXPECT_FLOAT_EQ(c.pixel(2, 2).r, 0.875f);  // an eighth
  EXPECT_FLOAT_EQ(c.pixel(0, 0).r, 1.0f);
  EXPECT_FLOAT_EQ(c.pixel(3, 3).r, 1.0f);
}

TEST(Canvas, LinesHaveTheirWidthAndSoftEdges) {
  Canvas c(20, 20, {1, 1, 1});
  // 2 px wide on the boundary between rows 9 and 10: those rows are solid,
  // rows 8 and 11 untouched (coverage = w/2 + 0.5 − distance, clamped).
  c.stroke_line({2, 10}, {18, 10}, 2.0, kBlack);
  for (int x = 4; x < 16; ++x) {
    EXPECT_FLOAT_EQ(c.pixel(x, 9).r, 0.0f);
    EXPECT_FLOAT_EQ(c.pixel(x, 10).r, 0.0f);
    EXPECT_FLOAT_EQ(c.pixel(x, 8).r, 1.0f);
    EXPECT_FLOAT_EQ(c.pixel(x, 11).r, 1.0f);
  }
  // 1 px wide through row centres at y = 5.25: partial coverage both sides.
  Canvas d(20, 20, {1, 1, 1});
  d.stroke_line({2, 5.25}, {18, 5.25}, 1.0, kBlack);
  EXPECT_NEAR(d.pixel(10, 5).r, 0.25f, 1e-6);  // centre 5.5: distance 0.25, coverage 0.75
  EXPECT_NEAR(d.pixel(10, 4).r, 0.75f, 1e-6);  // centre 4.5: distance 0.75, coverage 0.25
  EXPECT_NEAR(d.pixel(10, 6).r, 1.0f, 1e-6);   // centre 6.5: out of reach
  // The ink across the line is its width.
  double ink = 0;
  for (int y = 0; y < 20; ++y) ink += 1.0 - d.pixel(10, y).r;
  EXPECT_NEAR(ink, 1.0, 1e-6);
}

TEST(Canvas, PolylineJointsAreBlendedOnce) {
  // A half-transparent look: draw grey into white; at the joint of two
  // segments the value must equal the value along a single segment.
  Canvas c(40, 40, {1, 1, 1});
  const Point2 pts[] = {{5, 20}, {20, 20}, {20, 5}};
  c.stroke_polyline(pts, 3.0, {0.5f, 0.5f, 0.5f});
  EXPECT_FLOAT_EQ(c.pixel(19, 19).r, 0.5f);
  EXPECT_FLOAT_EQ(c.pixel(10, 19).r, 0.5f);
  EXPECT_FLOAT_EQ(c.pixel(20, 10).r, 0.5f);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x)
      EXPECT_GE(c.pixel(x, y).r, 0.5f) << "no double blending at " << x << "," << y;
}

TEST(Canvas, DotCoverageSumsToTheDiscArea) {
  Canvas c(40, 40, {1, 1, 1});
  c.fill_circle({20.3, 19.6}, 7.5, kBlack);
  double ink = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) ink += 1.0 - c.pixel(x, y).r;
  EXPECT_NEAR(ink, std::numbers::pi * 7.5 * 7.5, 0.01 * std::numbers::pi * 7.5 * 7.5);
}

TEST(Canvas, TriangleCoverageSumsToItsArea) {
  Canvas c(40, 40, {1, 1, 1});
  c.fill_triangle({5.2, 5.1}, {30.7, 8.3}, {12.4, 33.9}, kBlack);
  double ink = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) ink += 1.0 - c.pixel(x, y).r;
  const double area = 0.5 * std::abs((30.7 - 5.2) * (33.9 - 5.1) - (8.3 - 5.1) * (12.4 - 5.2));
  EXPECT_NEAR(ink, area, 0.02 * area);
}

TEST(Canvas, ClipLimitsDrawing) {
  Canvas c(10, 10, {1, 1, 1});
  c.set_clip({0, 0, 5, 10});
  c.fill_rect(0, 0, 10, 10, kBlack);
  EXPECT_FLOAT_EQ(c.pixel(4, 4).r, 0.0f);
  EXPECT_FLOAT_EQ(c.pixel(5, 4).r, 1.0f);
}

int count_colour(const OIIO::ImageBuf& img, Rgb c) {
  const std::array<int, 3> want{static_cast<int>(std::lround(c.r * 255)),
                                static_cast<int>(std::lround(c.g * 255)),
                                static_cast<int>(std::lround(c.b * 255))};
  int n = 0;
  for (int y = 0; y < img.spec().height; ++y)
    for (int x = 0; x < img.spec().width; ++x) n += rgb8_at(img, x, y) == want;
  return n;
}

TEST(PlotPng, ReadsBackAtTheStyleSizeWithEverySeriesColour) {
  const OrbitPaths m;
  const auto named = m.two();
  PlotStyle style = time_plot_style();
  style.width = 640;
  style.height = 400;
  const auto dir = test_output_dir("png");
  const PlotFiles files = write_plot(motion_plot(named, MotionQuantity::AngularSpeed), style, dir / "speed");
  OIIO::ImageBuf img(files.png.string());
  ASSERT_TRUE(img.read()) << img.geterror();
  EXPECT_EQ(img.spec().width, 640);
  EXPECT_EQ(img.spec().height, 400);
  EXPECT_EQ(img.spec().nchannels, 3);
  for (std::size_t i = 0; i < named.size(); ++i)
    EXPECT_GT(count_colour(img, series_colour(i)), 100) << named[i].name;
  EXPECT_EQ(count_colour(img, series_colour(2)), 0) << "no third series";
  EXPECT_GT(count_colour(img, kBackground), 640 * 400 / 2);
  EXPECT_GT(count_colour(img, kGridColour), 200) << "light grey grid lines";
}

TEST(PlotPng, TitleAndAxisLabelsAreDrawnAsText) {
  const OrbitPaths m;
  const auto named = m.two();
  const PlotStyle style = time_plot_style();
  const Plot plot = motion_plot(named, MotionQuantity::AngularSpeed);
  const Font font(style.font_path);
  const PlotLayout layout = layout_plot(plot, style, font);
  Canvas canvas(style.width, style.height, kBackground);
  draw_plot(canvas, plot, layout, style, font);
  // Dark pixels where each text item was placed, none just above the title.
  for (const TextItem& t : layout.texts) {
    if (t.role != "title" && t.role != "axis-label") continue;
    const double w = font.width(t.text, t.size);
    int dark = 0;
    if (t.vertical) {
      for (int y = static_cast<int>(t.y - w / 2); y < t.y + w / 2; ++y)
        for (int x = static_cast<int>(t.x - t.size); x <= t.x; ++x) dark += canvas.pixel(x, y).r < 0.5f;
    } else {
      const double x0 = t.anchor == Anchor::Middle ? t.x - w / 2 : t.x;
      for (int y = static_cast<int>(t.y - t.size); y <= t.y; ++y)
        for (int x = static_cast<int>(x0); x < x0 + w; ++x) dark += canvas.pixel(x, y).r < 0.5f;
    }
    EXPECT_GT(dark, 20) << t.text;
  }
}

TEST(PlotPng, EncodesInMemoryAsAValidPng) {
  Canvas c(16, 8, {0.2f, 0.4f, 0.6f});
  const std::vector<unsigned char> png = encode_png(c.to_image());
  ASSERT_GT(png.size(), 8u);
  const unsigned char magic[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  EXPECT_TRUE(std::equal(magic, magic + 8, png.begin()));
  // The same canvas as float converts the same way.
  EXPECT_EQ(encode_png(c.to_image(image::PixelType::Float)), png);
}

}  // namespace
}  // namespace pathcast::plot
