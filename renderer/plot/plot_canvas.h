// An RGB float raster with anti-aliased drawing: coverage is computed
// analytically per pixel from the distance of the pixel centre (x+0.5, y+0.5)
// to the shape (lines, dots, triangles) or from exact area overlap (boxes),
// so no supersampling is needed. Colours are display-referred, blended
// `dst·(1−c) + colour·c`. Coordinates are pixels, (0,0) the top-left corner.
#pragma once

#include <algorithm>
#include <span>
#include <vector>

#include "image/raster.h"
#include "plot/plot_model.h"
#include "plot/text_raster.h"

namespace pathcast::plot {

// A display value in [0, 1] as an 8-bit code (rounded; clamped first). The
// one conversion used for every 8-bit output, so images compare exactly.
inline unsigned char to_byte(float v) {
  return static_cast<unsigned char>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
}

struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // half-open [x0, x1) × [y0, y1)
  bool empty() const { return x1 <= x0 || y1 <= y0; }
};

struct Dash {
  double on = 0, off = 0;  // px; on == 0 means solid
};

class Canvas {
 public:
  Canvas() = default;
  Canvas(int width, int height, Rgb background = {1, 1, 1});
  // A copy of the part `r` of `source` (clipped to it), as its own canvas.
  Canvas(const Canvas& source, PixelRect r);

  int width() const { return w_; }
  int height() const { return h_; }
  Rgb pixel(int x, int y) const;
  const float* row(int y) const { return &rgb_[static_cast<std::size_t>(y) * w_ * 3]; }
  float* row(int y) { return &rgb_[static_cast<std::size_t>(y) * w_ * 3]; }

  // Drawing is limited to this rectangle (default: the whole canvas).
  void set_clip(PixelRect clip);
  void reset_clip() { clip_ = {0, 0, w_, h_}; }

  // An axis-aligned box [x0, x1) × [y0, y1) with fractional edges.
  void fill_rect(double x0, double y0, double x1, double y1, Rgb colour, float opacity = 1.0f);
  // A polyline of constant width with round joins and caps, blended once
  // (overlapping segments do not darken their joints).
  void stroke_polyline(std::span<const Point2> points, double width, Rgb colour, Dash dash = {});
  void stroke_line(Point2 a, Point2 b, double width, Rgb colour, Dash dash = {});
  void fill_circle(Point2 centre, double radius, Rgb colour);
  void fill_triangle(Point2 a, Point2 b, Point2 c, Rgb colour);
  // Blends a text mask whose baseline origin lands at pixel (x, y).
  void draw_text(const TextMask& mask, int x, int y, Rgb colour);

  // 8-bit (to_byte) or float RGB image of the canvas.
  image::Raster to_image(image::PixelType format = image::PixelType::UInt8) const;

 private:
  void blend(int x, int y, Rgb colour, float coverage);

  int w_ = 0, h_ = 0;
  std::vector<float> rgb_;
  std::vector<float> cover_;  // scratch for stroke_polyline, all zero between calls
  PixelRect clip_;
};

}  // namespace pathcast::plot
