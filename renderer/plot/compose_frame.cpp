#include "plot/compose_frame.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "base/colour.h"
#include "base/error.h"

namespace pathcast::plot {
namespace {

int auto_strip_height(int panel_h, int requested) {
  int g = requested > 0 ? requested : std::max(90, static_cast<int>(std::lround(panel_h / 3.0)));
  if ((panel_h + g) % 2 != 0) ++g;  // H.264 in yuv420p needs even dimensions (docs/outputs.md#video)
  return g;
}

// Raw access to the composed frame (a contiguous image::Raster).
struct FrameView {
  unsigned char* base;
  std::size_t row_bytes;
  bool u8;
  unsigned char* pixel(int x, int y) const {
    return base + static_cast<std::size_t>(y) * row_bytes + static_cast<std::size_t>(x) * 3 * (u8 ? 1 : 4);
  }
  float get(int x, int y, int c) const {
    const unsigned char* p = pixel(x, y);
    if (u8) return p[c] / 255.0f;
    float v;
    std::memcpy(&v, p + 4 * c, 4);
    return v;
  }
  void set(int x, int y, int c, float v) const {
    unsigned char* p = pixel(x, y);
    if (u8)
      p[c] = to_byte(v);
    else
      std::memcpy(p + 4 * c, &v, 4);
  }
};

}  // namespace

ComparisonComposer::ComparisonComposer(std::span<const NamedPath> methods, int panel_width, int panel_height,
                                       const ComposeOptions& options)
    : panel_w_(panel_width),
      panel_h_(panel_height),
      strip_(methods, static_cast<int>(methods.size()) * panel_width,
             auto_strip_height(panel_height, options.strip_height), options.font_path, options.samples),
      float_linear_(options.float_panels_linear) {
  if (methods.empty() || panel_width <= 0 || panel_height <= 0)
    throw Error(ExitCode::Internal, "comparison needs at least one method and a positive panel size");
  for (const NamedPath& m : methods) names_.push_back(m.name);

  // Labels: rendered once; only the box they sit in is ever touched.
  const Font font(options.font_path);
  const int px = options.label_px > 0 ? options.label_px
                                      : std::clamp(static_cast<int>(std::lround(panel_h_ / 18.0)), 11, 32);
  const int inset = std::max(4, static_cast<int>(std::lround(panel_h_ / 45.0)));
  const int pad_x = std::max(3, static_cast<int>(std::lround(0.5 * px)));
  const int pad_y = std::max(2, static_cast<int>(std::lround(0.3 * px)));
  const int cap = static_cast<int>(std::lround(kCapHeightEm * px));
  const int descent = static_cast<int>(std::lround(kDescentEm * px));
  for (int i = 0; i < panel_count(); ++i) {
    Label l;
    l.text = font.mask(names_[i], px);
    const int text_w = static_cast<int>(std::ceil(font.width(names_[i], px)));
    const int x0 = i * panel_w_ + inset, y0 = inset;
    l.box = {x0, y0, std::min(x0 + text_w + 2 * pad_x, (i + 1) * panel_w_),
             std::min(y0 + cap + descent + 2 * pad_y, panel_h_)};
    l.baseline_x = x0 + pad_x;
    l.baseline_y = y0 + pad_y + cap;
    labels_.push_back(std::move(l));
  }

  // The static strip in both output encodings.
  const Canvas& bg = strip_.background();
  const std::size_t n = static_cast<std::size_t>(bg.width()) * bg.height() * 3;
  strip_u8_.resize(n);
  strip_f32_.resize(n);
  for (int y = 0; y < bg.height(); ++y) {
    const float* src = bg.row(y);
    for (int k = 0; k < bg.width() * 3; ++k) {
      const std::size_t j = static_cast<std::size_t>(y) * bg.width() * 3 + k;
      strip_u8_[j] = to_byte(src[k]);
      strip_f32_[j] = float_linear_ ? srgb_to_linear(src[k]) : src[k];
    }
  }
}

PixelRect ComparisonComposer::panel_rect(int i) const {
  return {i * panel_w_, 0, (i + 1) * panel_w_, panel_h_};
}
PixelRect ComparisonComposer::label_box(int i) const { return labels_.at(i).box; }
PixelRect ComparisonComposer::strip_rect() const { return {0, panel_h_, width(), height()}; }

void ComparisonComposer::compose(std::span<const image::Raster* const> panels, double t,
                                 image::Raster& out) const {
  using image::PixelType;
  if (static_cast<int>(panels.size()) != panel_count())
    throw Error(ExitCode::Internal,
                fmt::format("comparison frame needs {} panels, got {}", panel_count(), panels.size()));
  const PixelType in_format = panels[0]->type();
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const image::Raster& s = *panels[i];
    if (s.width() != panel_w_ || s.height() != panel_h_ || s.channels() < 3 || s.channels() > 4 ||
        s.type() != in_format)
      throw Error(ExitCode::Internal,
                  fmt::format("panel {} is {}x{}x{} {}, expected {}x{} RGB(A) {}", i, s.width(), s.height(),
                              s.channels(), image::to_string(s.type()), panel_w_, panel_h_,
                              image::to_string(in_format)));
  }
  const bool u8 = in_format == PixelType::UInt8;
  const PixelType format = u8 ? PixelType::UInt8 : PixelType::Float;
  if (out.width() != width() || out.height() != height() || out.channels() != 3 || out.type() != format)
    out = image::Raster(width(), height(), 3, format);
  const FrameView f{out.data(), out.row_bytes(), u8};
  const std::size_t px_bytes = out.pixel_bytes();

  // Panels, bit for bit: rows are copied when the layout allows, otherwise
  // converted value by value (exactly: 8-bit to 8-bit, half or float to float).
  for (int i = 0; i < panel_count(); ++i) {
    const image::Raster& p = *panels[i];
    if (p.channels() == 3 && p.type() == format) {
      for (int y = 0; y < panel_h_; ++y)
        std::memcpy(f.pixel(i * panel_w_, y), p.pixel(0, y), panel_w_ * px_bytes);
    } else if (u8) {
      for (int y = 0; y < panel_h_; ++y)
        for (int x = 0; x < panel_w_; ++x) std::memcpy(f.pixel(i * panel_w_ + x, y), p.pixel(x, y), 3);
    } else {
      for (int y = 0; y < panel_h_; ++y)
        for (int x = 0; x < panel_w_; ++x)
          for (int c = 0; c < 3; ++c) f.set(i * panel_w_ + x, y, c, p.get(x, y, c));
    }
  }

  // Labels: darken the box, then white text, both only inside the box.
  // Black and white are 0 and 1 in linear and display encodings alike.
  for (const Label& l : labels_) {
    const int left = l.baseline_x - l.text.origin_x, top = l.baseline_y - l.text.origin_y;
    for (int y = l.box.y0; y < l.box.y1; ++y)
      for (int x = l.box.x0; x < l.box.x1; ++x) {
        const int mx = x - left, my = y - top;
        const float m =
            (mx >= 0 && my >= 0 && mx < l.text.width && my < l.text.height) ? l.text.at(mx, my) : 0.0f;
        for (int c = 0; c < 3; ++c) {
          const float dark = f.get(x, y, c) * (1.0f - kLabelBoxOpacity);
          f.set(x, y, c, dark + (1.0f - dark) * m);
        }
      }
  }

  // The strip: the static picture, then the cursor band over it.
  const int sw = strip_.width();
  for (int y = 0; y < strip_height(); ++y) {
    unsigned char* dst = f.pixel(0, panel_h_ + y);
    if (u8)
      std::memcpy(dst, &strip_u8_[static_cast<std::size_t>(y) * sw * 3], sw * 3);
    else
      std::memcpy(dst, &strip_f32_[static_cast<std::size_t>(y) * sw * 3], sw * 3 * sizeof(float));
  }
  const PixelRect band = strip_.cursor_band(t);
  const Canvas patch = strip_.cursor_patch(t);
  for (int y = 0; y < patch.height(); ++y) {
    const float* src = patch.row(y);
    for (int x = 0; x < patch.width(); ++x)
      for (int c = 0; c < 3; ++c) {
        const float v = src[3 * x + c];
        f.set(band.x0 + x, panel_h_ + band.y0 + y, c, u8 || !float_linear_ ? v : srgb_to_linear(v));
      }
  }
}

image::Raster ComparisonComposer::compose(std::span<const image::Raster* const> panels, double t) const {
  image::Raster out;
  compose(panels, t, out);
  return out;
}

}  // namespace pathcast::plot
