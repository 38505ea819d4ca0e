// Plot layout: where everything of a Plot goes, in pixels. The SVG and PNG
// writers both draw from this one layout, so the two outputs agree to the
// pixel. Text is measured with the same font file the PNG is drawn with.
#pragma once

#include <string>
#include <vector>

#include "plot/plot_model.h"
#include "plot/text_raster.h"

namespace pathcast::plot {

struct PlotStyle {
  int width = 1000, height = 600;  // output size in pixels
  std::string font_path = kDefaultFontPath;
  int title_px = 22, subtitle_px = 14, label_px = 15, tick_px = 13, legend_px = 14, marker_px = 12;
  double margin = 18;       // around everything
  double line_width = 2.5;  // series curves
  // Compact (the comparison strip): no title rows, the y label heads the
  // axis instead of running up it, the x label ends the tick row, and
  // markers have no labels.
  bool compact = false;
};

enum class Anchor { Start, Middle, End };

struct TextItem {
  std::string text;
  double x = 0, y = 0;  // baseline point the anchor refers to (vertical: rotated about it)
  int size = 12;
  Rgb colour;
  Anchor anchor = Anchor::Start;
  bool vertical = false;  // reads upwards (a y-axis label)
  bool halo = false;      // a white outline keeps it legible over curves
  std::string role;       // "title", "tick", "legend", ... (SVG class)
};

enum class SwatchKind { Line, Arrow, Dot };

struct LegendSwatch {
  SwatchKind kind = SwatchKind::Line;
  Rgb colour;
  double x0 = 0, x1 = 0, y = 0;  // the swatch spans [x0, x1] on the line y
};

// Neutral colours of the chrome (everything that is not data).
inline constexpr Rgb kTextColour = rgb8(0x22, 0x22, 0x22);
inline constexpr Rgb kTickTextColour = rgb8(0x44, 0x44, 0x44);
inline constexpr Rgb kGridColour = rgb8(0xE4, 0xE4, 0xE4);
inline constexpr Rgb kFrameColour = rgb8(0x99, 0x99, 0x99);
inline constexpr Rgb kMarkerColour = rgb8(0x80, 0x80, 0x80);
inline constexpr Rgb kBackground = rgb8(0xFF, 0xFF, 0xFF);

struct PlotLayout {
  int width = 0, height = 0;
  double left = 0, top = 0, right = 0, bottom = 0;  // the plot area, pixel edges
  double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;    // data range of the plot area
  double x_step = 1, y_step = 1;
  std::vector<double> x_ticks, y_ticks;  // data values (grid lines and labels)
  bool x_inverted = false, y_inverted = false;
  double tick_length = 5;
  std::vector<TextItem> texts;
  std::vector<LegendSwatch> swatches;

  double px(double x) const;  // data x -> pixel x
  double py(double y) const;  // data y -> pixel y
  Point2 map(Point2 p) const { return {px(p.x), py(p.y)}; }
  double scale_x() const { return (right - left) / (x_hi - x_lo); }  // px per data unit
  double scale_y() const { return (bottom - top) / (y_hi - y_lo); }
};

PlotLayout layout_plot(const Plot& plot, const PlotStyle& style, const Font& font);

}  // namespace pathcast::plot
