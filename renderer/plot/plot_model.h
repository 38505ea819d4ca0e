// A small plot model shared by the SVG and PNG writers: what to draw, in
// data coordinates. Layout (plot_layout.h) turns it into pixels; the writers
// (plot_svg.h, plot_raster.h) draw the same layout, so the two files match.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace pathcast::plot {

// A display-referred colour, components in [0, 1] (sRGB-encoded, as in a PNG).
struct Rgb {
  float r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

constexpr Rgb rgb8(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  return {r / 255.0f, g / 255.0f, b / 255.0f};
}

// Okabe & Ito (2008), "Color Universal Design": distinguishable under the
// common colour-vision deficiencies. Yellow is left out: it vanishes on white.
inline constexpr std::array<Rgb, 7> kSeriesPalette{
    rgb8(0x00, 0x72, 0xB2),  // blue
    rgb8(0xD5, 0x5E, 0x00),  // vermillion
    rgb8(0x00, 0x9E, 0x73),  // bluish green
    rgb8(0xCC, 0x79, 0xA7),  // reddish purple
    rgb8(0xE6, 0x9F, 0x00),  // orange
    rgb8(0x56, 0xB4, 0xE9),  // sky blue
    rgb8(0x00, 0x00, 0x00),  // black
};

// The colour of the i-th method everywhere (plots, comparison strip).
constexpr Rgb series_colour(std::size_t i) { return kSeriesPalette[i % kSeriesPalette.size()]; }

struct Point2 {
  double x = 0, y = 0;
};

// A named curve. Points are drawn in order as one polyline; two points with
// the same x draw a vertical step (one-sided limits at a key).
struct Series {
  std::string name;
  Rgb colour;
  std::vector<Point2> points;
  bool in_legend = true;
};

// A dashed vertical line across the plot area (key times), labelled above it.
struct VerticalMarker {
  double x = 0;
  std::string label;
};

// A labelled dot (key positions in the top-down plot).
struct PointMarker {
  Point2 at;
  std::string label;
};

struct PointGroup {
  std::string name;  // legend entry; empty: not in the legend
  Rgb colour;
  std::vector<PointMarker> points;
};

struct Arrow {
  Point2 from, to;
};

// Arrows of one colour (view directions of one method).
struct ArrowGroup {
  std::string name;  // legend entry; empty: not in the legend
  Rgb colour;
  std::vector<Arrow> arrows;
};

struct Axis {
  std::string label;          // with units, e.g. "time (s)"
  bool nice_bounds = true;    // widen the range to the enclosing ticks
  bool include_zero = false;  // the range always contains 0
  bool inverted = false;      // values grow downwards (y) or leftwards (x)
};

struct Plot {
  std::string title;
  std::string subtitle;  // one explanatory line under the title (optional)
  Axis x, y;
  bool equal_aspect = false;  // one data unit is as many pixels along x as along y
  std::vector<Series> series;
  std::vector<VerticalMarker> markers;
  std::vector<PointGroup> point_groups;
  std::vector<ArrowGroup> arrow_groups;
};

}  // namespace pathcast::plot
