// Comparison frames: size, bit-identical panels outside the label boxes,
// legible labels, a static strip reused for every frame, and a cursor that
// follows the frame time.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "base/error.h"
#include "output/atomic_file.h"
#include "plot/compose_frame.h"
#include "plot/plot_output.h"
#include "plot/plot_raster.h"
#include "plots_test_support.h"

namespace pathcast::plot {
namespace {

using namespace testing;

// A panel of random pixels (every bit matters for the identity checks).
OIIO::ImageBuf noise_panel(int w, int h, int channels, OIIO::TypeDesc format, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<float> px(static_cast<std::size_t>(w) * h * channels);
  for (float& v : px) v = u(rng);
  OIIO::ImageBuf img(OIIO::ImageSpec(w, h, channels, format));
  img.set_pixels(OIIO::ROI(0, w, 0, h, 0, 1, 0, channels), OIIO::TypeDesc::FLOAT, px.data());
  return img;
}

// A smooth panel that looks like a frame: sky gradient and a ball, per method.
OIIO::ImageBuf picture_panel(int w, int h, float hue) {
  OIIO::ImageBuf img(OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::UINT8));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float v = static_cast<float>(y) / h;
      float c[3] = {0.55f + 0.3f * v, 0.7f + 0.15f * v, 0.95f - 0.1f * v};
      const float dx = x - w * (0.35f + 0.3f * hue), dy = y - h * 0.6f;
      if (dx * dx + dy * dy < 0.06f * w * w) c[0] = 0.85f, c[1] = 0.35f + 0.3f * hue, c[2] = 0.2f;
      img.setpixel(x, y, c, 3);
    }
  return img;
}

// compose() on OIIO images: the panels as rasters, the frame back as an image.
OIIO::ImageBuf compose(const ComparisonComposer& c, std::span<const OIIO::ImageBuf* const> panels, double t) {
  std::vector<image::Raster> rasters;
  std::vector<const image::Raster*> pointers;
  for (const OIIO::ImageBuf* p : panels) rasters.push_back(to_raster(*p));
  for (const image::Raster& r : rasters) pointers.push_back(&r);
  return to_imagebuf(c.compose(pointers, t));
}

bool inside(const PixelRect& r, int x, int y) { return x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1; }

// Pixel of `frame` equals pixel (x - dx, y) of `panel`, channel by channel, as stored bits.
bool same_bits(const OIIO::ImageBuf& frame, int fx, int fy, const OIIO::ImageBuf& panel, int px, int py) {
  const std::size_t size = frame.spec().format.size();
  return std::memcmp(frame.pixeladdr(fx, fy), panel.pixeladdr(px, py), 3 * size) == 0;
}

TEST(Compose, FrameIsNPanelsWideAndPanelPlusStripHighAndEven) {
  const OrbitPaths m;
  const auto three = m.three();
  const ComparisonComposer c(three, 96, 64);
  EXPECT_EQ(c.width(), 3 * 96);
  EXPECT_EQ(c.height(), 64 + c.strip_height());
  EXPECT_EQ(c.height() % 2, 0);
  EXPECT_GE(c.strip_height(), 64 / 3);
  const ComparisonComposer odd(three, 96, 63);
  EXPECT_EQ(odd.height() % 2, 0) << "H+G must be even for H.264";
  ComposeOptions o;
  o.strip_height = 120;
  EXPECT_EQ(ComparisonComposer(three, 64, 360, o).strip_height(), 120);
  EXPECT_EQ(ComparisonComposer(three, 64, 361, o).strip_height(), 121);
  EXPECT_EQ(ComparisonComposer(three, 64, 360).strip_height(), 120);  // H/3
  EXPECT_EQ(ComparisonComposer(three, 64, 480).strip_height(), 160);

  const OIIO::ImageBuf a = noise_panel(96, 64, 3, OIIO::TypeDesc::UINT8, 1),
                       b = noise_panel(96, 64, 3, OIIO::TypeDesc::UINT8, 2),
                       d = noise_panel(96, 64, 3, OIIO::TypeDesc::UINT8, 3);
  const OIIO::ImageBuf* panels[] = {&a, &b, &d};
  const OIIO::ImageBuf frame = compose(c, panels, 1.0);
  EXPECT_EQ(frame.spec().width, c.width());
  EXPECT_EQ(frame.spec().height, c.height());
  EXPECT_EQ(frame.spec().nchannels, 3);
  EXPECT_EQ(frame.spec().format, OIIO::TypeDesc::UINT8);
}

void expect_panels_identical_outside_labels(OIIO::TypeDesc format, int channels) {
  const OrbitPaths m;
  const auto two = m.two();
  const ComparisonComposer c(two, 80, 60);
  const OIIO::ImageBuf a = noise_panel(80, 60, channels, format, 7),
                       b = noise_panel(80, 60, channels, format, 8);
  const OIIO::ImageBuf* panels[] = {&a, &b};
  const OIIO::ImageBuf frame = compose(c, panels, 2.0);
  const OIIO::TypeDesc out_format =
      format == OIIO::TypeDesc::UINT8 ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT;
  ASSERT_EQ(frame.spec().format, out_format);
  int outside = 0, changed_inside = 0;
  for (int i = 0; i < 2; ++i) {
    const OIIO::ImageBuf& p = i == 0 ? a : b;
    const PixelRect box = c.label_box(i);
    ASSERT_FALSE(box.empty());
    EXPECT_TRUE(inside(c.panel_rect(i), box.x0, box.y0) && inside(c.panel_rect(i), box.x1 - 1, box.y1 - 1));
    for (int y = 0; y < 60; ++y)
      for (int x = 0; x < 80; ++x) {
        const int fx = i * 80 + x;
        if (inside(box, fx, y)) {
          float fv[3], pv[4];
          frame.getpixel(fx, y, fv, 3);
          p.getpixel(x, y, pv, 4);
          changed_inside += fv[0] != pv[0] || fv[1] != pv[1] || fv[2] != pv[2];
          continue;
        }
        if (out_format == format && channels == 3) {
          ASSERT_TRUE(same_bits(frame, fx, y, p, x, y)) << "panel " << i << " pixel " << x << "," << y;
        } else {
          float fv[3], pv[4];
          frame.getpixel(fx, y, fv, 3);
          p.getpixel(x, y, pv, 4);
          ASSERT_TRUE(fv[0] == pv[0] && fv[1] == pv[1] && fv[2] == pv[2])
              << "panel " << i << " pixel " << x << "," << y;
        }
        ++outside;
      }
  }
  EXPECT_GT(outside, 2 * 80 * 60 * 3 / 4);  // the boxes are small
  EXPECT_GT(changed_inside, 0);             // and the labels are really drawn
}

TEST(Compose, PanelsAreBitIdenticalOutsideTheLabelBoxes8Bit) {
  expect_panels_identical_outside_labels(OIIO::TypeDesc::UINT8, 3);
}
TEST(Compose, PanelsAreBitIdenticalOutsideTheLabelBoxesFloat) {
  expect_panels_identical_outside_labels(OIIO::TypeDesc::FLOAT, 3);
}
TEST(Compose, AlphaOfRgbaPanelsIsDroppedAndRgbKept) {
  expect_panels_identical_outside_labels(OIIO::TypeDesc::FLOAT, 4);
  expect_panels_identical_outside_labels(OIIO::TypeDesc::HALF, 3);
}

TEST(Compose, LabelBoxHoldsLegibleTextOverADarkenedPanel) {
  const OrbitPaths m;
  const auto two = m.two();
  const ComparisonComposer c(two, 320, 180);
  // A uniform mid-grey panel: the box darkens it, the text is near white.
  OIIO::ImageBuf grey(OIIO::ImageSpec(320, 180, 3, OIIO::TypeDesc::UINT8));
  const float g[3] = {0.5f, 0.5f, 0.5f};
  OIIO::ImageBufAlgo::fill(grey, g);
  const OIIO::ImageBuf* panels[] = {&grey, &grey};
  const OIIO::ImageBuf frame = compose(c, panels, 0.0);
  for (int i = 0; i < 2; ++i) {
    const PixelRect box = c.label_box(i);
    int dark = 0, bright = 0, total = 0;
    for (int y = box.y0; y < box.y1; ++y)
      for (int x = box.x0; x < box.x1; ++x) {
        const auto p = rgb8_at(frame, x, y);
        dark += p[0] == 51;  // 128 · (1 − 0.6), the box alone
        bright += p[0] > 220;
        ++total;
      }
    EXPECT_GT(bright, 10) << "text pixels in label " << i;
    EXPECT_GT(dark, total / 2) << "box background in label " << i;
    // Wider name, wider box: "squad" vs "slerp" are close, the box fits its text.
    EXPECT_LT(box.x1 - box.x0, 160);
    EXPECT_LT(box.y1 - box.y0, 60);
  }
}

// Columns of the strip where `frame` differs from the static background.
std::vector<int> changed_strip_columns(const ComparisonComposer& c, const OIIO::ImageBuf& frame) {
  const OIIO::ImageBuf bg = to_imagebuf(c.strip().background().to_image(image::PixelType::UInt8));
  std::vector<int> cols;
  for (int x = 0; x < c.width(); ++x)
    for (int y = 0; y < c.strip_height(); ++y)
      if (rgb8_at(frame, x, c.panel_height() + y) != rgb8_at(bg, x, y)) {
        cols.push_back(x);
        break;
      }
  return cols;
}

TEST(Compose, CursorFollowsTheFrameTimeAndNothingElseInTheStripChanges) {
  const OrbitPaths m;
  const auto two = m.two();
  const ComparisonComposer c(two, 160, 90);
  const OIIO::ImageBuf a = noise_panel(160, 90, 3, OIIO::TypeDesc::UINT8, 3);
  const OIIO::ImageBuf* panels[] = {&a, &a};
  const image::Raster raster = to_raster(a);
  const image::Raster* rasters[] = {&raster, &raster};
  image::Raster reused;  // one frame composed into again and again
  OIIO::ImageBuf frame;
  double last_x = -1;
  for (double t : {0.0, 0.8, 2.5, 3.9, 6.0}) {
    c.compose(rasters, t, reused);
    frame = to_imagebuf(reused);
    const std::vector<int> cols = changed_strip_columns(c, frame);
    ASSERT_FALSE(cols.empty()) << "no cursor at t = " << t;
    const double x = c.cursor_x(t);
    EXPECT_LE(cols.front(), x);
    EXPECT_GE(cols.back() + 1, x);
    EXPECT_LT(cols.back() - cols.front(), 16) << "only a narrow band changes";
    EXPECT_GT(x, last_x) << "the cursor moves right with time";
    last_x = x;
  }
  // The time axis spans the plot area: t0 at its left edge, t_end at its right.
  EXPECT_NEAR(c.cursor_x(0.0), c.strip().layout().left, 1e-9);
  EXPECT_NEAR(c.cursor_x(6.0), c.strip().layout().right, 1e-9);
  EXPECT_NEAR(c.cursor_x(3.0), 0.5 * (c.strip().layout().left + c.strip().layout().right), 1e-9);
}

TEST(Compose, StripShowsEveryMethodColour) {
  const OrbitPaths m;
  const auto three = m.three();
  const ComparisonComposer c(three, 200, 120);
  const OIIO::ImageBuf bg = to_imagebuf(c.strip().background().to_image(image::PixelType::UInt8));
  for (std::size_t i = 0; i < three.size(); ++i) {
    const Rgb want = series_colour(i);
    const std::array<int, 3> w{static_cast<int>(std::lround(want.r * 255)),
                               static_cast<int>(std::lround(want.g * 255)),
                               static_cast<int>(std::lround(want.b * 255))};
    int hits = 0;
    for (int y = 0; y < bg.spec().height; ++y)
      for (int x = 0; x < bg.spec().width; ++x) hits += rgb8_at(bg, x, y) == w;
    EXPECT_GT(hits, 20) << three[i].name;
  }
}

TEST(Compose, LinearFloatFramesGetALinearStrip) {
  const OrbitPaths m;
  const auto two = m.two();
  const ComparisonComposer c(two, 100, 60);
  const OIIO::ImageBuf a8 = noise_panel(100, 60, 3, OIIO::TypeDesc::UINT8, 4);
  const OIIO::ImageBuf af = noise_panel(100, 60, 3, OIIO::TypeDesc::FLOAT, 4);
  const OIIO::ImageBuf* p8[] = {&a8, &a8};
  const OIIO::ImageBuf* pf[] = {&af, &af};
  const OIIO::ImageBuf f8 = compose(c, p8, 1.0), ff = compose(c, pf, 1.0);
  int checked = 0;
  for (int y = c.panel_height(); y < c.height(); ++y)
    for (int x = 0; x < c.width(); ++x) {
      float d[3], l[3];
      f8.getpixel(x, y, d, 3);
      ff.getpixel(x, y, l, 3);
      for (int k = 0; k < 3; ++k) {
        const float expected = d[k] <= 0.04045f ? d[k] / 12.92f : std::pow((d[k] + 0.055f) / 1.055f, 2.4f);
        ASSERT_NEAR(l[k], expected, 0.01f) << x << "," << y;  // 8-bit rounding of the display value
      }
      ++checked;
    }
  EXPECT_EQ(checked, c.width() * c.strip_height());
}

TEST(Compose, MismatchedPanelsAreAnInternalError) {
  const OrbitPaths m;
  const auto two = m.two();
  const ComparisonComposer c(two, 40, 30);
  const OIIO::ImageBuf a = noise_panel(40, 30, 3, OIIO::TypeDesc::UINT8, 1);
  const OIIO::ImageBuf small = noise_panel(39, 30, 3, OIIO::TypeDesc::UINT8, 1);
  const OIIO::ImageBuf flt = noise_panel(40, 30, 3, OIIO::TypeDesc::FLOAT, 1);
  const OIIO::ImageBuf* one[] = {&a};
  const OIIO::ImageBuf* wrong_size[] = {&a, &small};
  const OIIO::ImageBuf* mixed[] = {&a, &flt};
  for (auto panels :
       {std::span<const OIIO::ImageBuf* const>(one), std::span<const OIIO::ImageBuf* const>(wrong_size),
        std::span<const OIIO::ImageBuf* const>(mixed)}) {
    try {
      (void)compose(c, panels, 0.0);
      ADD_FAILURE() << "accepted bad panels";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::Internal);
    }
  }
}

// Writes a sample frame for people to look at (build/test-output/plots/compose).
TEST(Compose, SampleFrame) {
  const OrbitPaths m;
  const auto three = m.three();
  const ComparisonComposer c(three, 320, 180);
  const OIIO::ImageBuf a = picture_panel(320, 180, 0.0f), b = picture_panel(320, 180, 0.5f),
                       d = picture_panel(320, 180, 1.0f);
  const OIIO::ImageBuf* panels[] = {&a, &b, &d};
  const auto dir = test_output_dir("compose");
  const OIIO::ImageBuf frame = compose(c, panels, 2.1);
  output::write_file_atomically(dir / "compare_frame.png", encode_png(to_raster(frame)));
  OIIO::ImageBuf back((dir / "compare_frame.png").string());
  ASSERT_TRUE(back.read());
  EXPECT_EQ(back.spec().width, 960);
  EXPECT_EQ(back.spec().height, 180 + c.strip_height());
}

}  // namespace
}  // namespace pathcast::plot
