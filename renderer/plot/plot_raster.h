// The PNG side of the plots: a Plot drawn into a Canvas from its layout,
// anti-aliased (plot_canvas.h), text by our FreeType rasteriser (text_raster.h).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "image/raster.h"
#include "plot/plot_canvas.h"
#include "plot/plot_layout.h"

namespace pathcast::plot {

// Line widths and sizes of the chrome, shared with the SVG writer.
inline constexpr double kGridWidth = 1.0;
inline constexpr double kMarkerWidth = 1.25;
inline constexpr Dash kMarkerDash{5.0, 4.0};
inline constexpr double kArrowWidth = 1.75;
inline constexpr double kArrowHeadLength = 8.0, kArrowHeadHalfWidth = 3.75;
inline constexpr double kDotRadius = 4.5, kDotRing = 1.75;

// Pixel-centre position of a crisp one-pixel line near coordinate v.
inline double crisp(double v) { return std::floor(v) + 0.5; }

// The head of an arrow ending at `tip`, coming from `from` (image pixels):
// the triangle (tip, left barb, right barb). Used by both writers.
struct ArrowHead {
  Point2 tip, left, right;
  Point2 shaft_end;  // where the shaft stops (the head's base)
};
ArrowHead arrow_head(Point2 from, Point2 tip);

void draw_plot(Canvas& canvas, const Plot& plot, const PlotLayout& layout, const PlotStyle& style,
               const Font& font);

// Draws `text` on the canvas as the layout placed it (anchor, rotation, halo).
void draw_text_item(Canvas& canvas, const TextItem& item, const Font& font);

// The plot as an 8-bit RGB image of style.width × style.height.
image::Raster render_plot_image(const Plot& plot, const PlotStyle& style);

// PNG file bytes of a 1–4 channel image (image/png_encoder.h); float
// values become 8-bit by to_byte. Throws Error(Internal) if the encoder fails.
std::vector<unsigned char> encode_png(const image::Raster& image);

}  // namespace pathcast::plot
