// Comparison frames (`pathcast compare`, docs/outputs.md#compare): N separately rendered
// panels of W×H side by side, each labelled with its method's name, over a
// graph strip of height G showing |ω(t)| of every method with a cursor at
// the frame time. The frame is (N·W) × (H+G), with H+G even for H.264.
//
// Pixel contract (tests rely on it): outside its label box a panel is
// copied bit for bit. The label box of panel i is label_box(i): a small
// rectangle inset from the panel's top-left corner, darkened (60 % black)
// behind white text. The strip's static part (curves, key ticks, legend) is
// drawn once at construction; compose() only copies it and draws the cursor.
// The width N·W is kept as given: for H.264 the panels must have an even
// total width (only the height is evened out here). compose() is const and
// keeps no state, so frames may be composed on several threads at once.
// The paths are read only while the constructor runs.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "image/raster.h"
#include "plot/compose_strip.h"
#include "plot/plot_motion.h"
#include "plot/text_raster.h"

namespace pathcast::plot {

inline constexpr float kLabelBoxOpacity = 0.6f;

struct ComposeOptions {
  int strip_height = 0;  // 0: max(90, round(H/3)); either way raised by one if H+G would be odd
  std::string font_path = kDefaultFontPath;
  int label_px = 0;  // method-name font size; 0: clamp(round(H/18), 11, 32)
  // Float panels hold linear values (the renderer's film, EXR frames): the
  // strip is converted from display (sRGB) to linear to match. 8-bit panels
  // are display-referred (PNG frames) and get the strip as drawn.
  bool float_panels_linear = true;
  int samples = 800;  // |ω| samples across the strip
};

class ComparisonComposer {
 public:
  // One method per panel, in order; all paths share the time range of the
  // first. Throws Error(NoInput) if the font cannot be used.
  ComparisonComposer(std::span<const NamedPath> methods, int panel_width, int panel_height,
                     const ComposeOptions& options = {});

  int panel_count() const { return static_cast<int>(names_.size()); }
  int panel_width() const { return panel_w_; }
  int panel_height() const { return panel_h_; }
  int strip_height() const { return strip_.height(); }
  int width() const { return panel_count() * panel_w_; }
  int height() const { return panel_h_ + strip_height(); }

  PixelRect panel_rect(int i) const;  // in frame pixels
  PixelRect label_box(int i) const;   // in frame pixels, inside panel_rect(i)
  PixelRect strip_rect() const;
  // Frame x of the cursor's centre line at time t (fractional).
  double cursor_x(double t) const { return strip_.cursor_x(t); }
  const GraphStrip& strip() const { return strip_; }

  // Composes the frame for time t into `out` (reallocated only if its size
  // or format differ). Panels: panel_count() images of panel_width() ×
  // panel_height(), 3 or 4 channels (alpha is dropped), all of one pixel
  // format; 8-bit panels give an 8-bit frame, anything else a float frame.
  // Throws Error(Internal) on a mismatch.
  void compose(std::span<const image::Raster* const> panels, double t, image::Raster& out) const;
  image::Raster compose(std::span<const image::Raster* const> panels, double t) const;

 private:
  struct Label {
    PixelRect box;  // frame pixels
    int baseline_x = 0, baseline_y = 0;
    TextMask text;
  };

  std::vector<std::string> names_;
  int panel_w_ = 0, panel_h_ = 0;
  GraphStrip strip_;
  std::vector<Label> labels_;
  bool float_linear_ = true;
  std::vector<unsigned char> strip_u8_;  // the static strip, row-major RGB, per output format
  std::vector<float> strip_f32_;
};

}  // namespace pathcast::plot
