#include "plot/plot_raster.h"

#include <cmath>

#include "base/error.h"
#include "image/png_encoder.h"

namespace pathcast::plot {

ArrowHead arrow_head(Point2 from, Point2 tip) {
  const double dx = tip.x - from.x, dy = tip.y - from.y;
  const double len = std::hypot(dx, dy);
  const double ux = len > 0 ? dx / len : 1.0, uy = len > 0 ? dy / len : 0.0;
  // A head never longer than the arrow itself: short arrows stay arrows.
  const double hl = std::min(kArrowHeadLength, std::max(len, 0.0));
  const double hw = kArrowHeadHalfWidth * (hl / kArrowHeadLength);
  const Point2 base{tip.x - ux * hl, tip.y - uy * hl};
  return {tip,
          {base.x - uy * hw, base.y + ux * hw},
          {base.x + uy * hw, base.y - ux * hw},
          {tip.x - ux * hl * 0.8, tip.y - uy * hl * 0.8}};
}

void draw_text_item(Canvas& canvas, const TextItem& t, const Font& font) {
  TextMask m = font.mask(t.text, t.size);
  const double w = font.width(t.text, t.size);
  const double shift = t.anchor == Anchor::Start ? 0.0 : t.anchor == Anchor::Middle ? w / 2 : w;
  int x = static_cast<int>(std::lround(t.x)), y = static_cast<int>(std::lround(t.y));
  if (t.vertical) {
    m = rotated_ccw(m);
    y = static_cast<int>(std::lround(t.y + shift));  // the text starts at the bottom
  } else {
    x = static_cast<int>(std::lround(t.x - shift));
  }
  if (t.halo)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (dx != 0 || dy != 0) canvas.draw_text(m, x + dx, y + dy, kBackground);
  canvas.draw_text(m, x, y, t.colour);
}

namespace {

void draw_swatch(Canvas& c, const LegendSwatch& s, double line_width) {
  switch (s.kind) {
    case SwatchKind::Line:
      c.stroke_line({s.x0 + 2, s.y}, {s.x1 - 2, s.y}, line_width, s.colour);
      break;
    case SwatchKind::Arrow: {
      const ArrowHead h = arrow_head({s.x0 + 2, s.y}, {s.x1 - 2, s.y});
      c.stroke_line({s.x0 + 2, s.y}, h.shaft_end, kArrowWidth, s.colour);
      c.fill_triangle(h.tip, h.left, h.right, s.colour);
      break;
    }
    case SwatchKind::Dot:
      c.fill_circle({0.5 * (s.x0 + s.x1), s.y}, kDotRadius, s.colour);
      break;
  }
}

}  // namespace

void draw_plot(Canvas& c, const Plot& plot, const PlotLayout& L, const PlotStyle& style, const Font& font) {
  // Grid, then the frame and ticks, then data: data is never hidden by chrome.
  for (double v : L.x_ticks) {
    const double x = crisp(L.px(v));
    c.stroke_line({x, L.top}, {x, L.bottom}, kGridWidth, kGridColour);
    c.stroke_line({x, L.bottom}, {x, L.bottom + L.tick_length}, kGridWidth, kFrameColour);
  }
  for (double v : L.y_ticks) {
    const double y = crisp(L.py(v));
    c.stroke_line({L.left, y}, {L.right, y}, kGridWidth, kGridColour);
    c.stroke_line({L.left - L.tick_length, y}, {L.left, y}, kGridWidth, kFrameColour);
  }
  const double l = crisp(L.left), r = crisp(L.right), t = crisp(L.top), b = crisp(L.bottom);
  const Point2 frame[5] = {{l, t}, {r, t}, {r, b}, {l, b}, {l, t}};
  for (const VerticalMarker& m : plot.markers) {
    const double x = crisp(L.px(m.x));
    c.stroke_line({x, L.top}, {x, L.bottom}, kMarkerWidth, kMarkerColour, kMarkerDash);
  }
  c.stroke_polyline(frame, kGridWidth, kFrameColour);

  // Data is clipped to the plot area, widened by a line width so a curve
  // lying on the frame keeps its full thickness.
  const int pad = static_cast<int>(std::ceil(style.line_width));
  c.set_clip({static_cast<int>(L.left) - pad, static_cast<int>(L.top) - pad,
              static_cast<int>(L.right) + pad + 1, static_cast<int>(L.bottom) + pad + 1});
  std::vector<Point2> pts;
  for (const Series& s : plot.series) {
    pts.clear();
    for (const Point2& p : s.points) pts.push_back(L.map(p));
    c.stroke_polyline(pts, style.line_width, s.colour);
  }
  for (const ArrowGroup& g : plot.arrow_groups)
    for (const Arrow& a : g.arrows) {
      const Point2 from = L.map(a.from), tip = L.map(a.to);
      const ArrowHead h = arrow_head(from, tip);
      c.stroke_line(from, h.shaft_end, kArrowWidth, g.colour);
      c.fill_triangle(h.tip, h.left, h.right, g.colour);
    }
  for (const PointGroup& g : plot.point_groups)
    for (const PointMarker& p : g.points) {
      const Point2 q = L.map(p.at);
      c.fill_circle(q, kDotRadius + kDotRing, kBackground);
      c.fill_circle(q, kDotRadius, g.colour);
    }
  c.reset_clip();

  for (const LegendSwatch& s : L.swatches) draw_swatch(c, s, style.line_width);
  for (const TextItem& item : L.texts) draw_text_item(c, item, font);
}

image::Raster render_plot_image(const Plot& plot, const PlotStyle& style) {
  const Font font(style.font_path);
  const PlotLayout layout = layout_plot(plot, style, font);
  Canvas canvas(style.width, style.height, kBackground);
  draw_plot(canvas, plot, layout, style, font);
  return canvas.to_image(image::PixelType::UInt8);
}

std::vector<unsigned char> encode_png(const image::Raster& image) {
  if (image.empty()) throw Error(ExitCode::Internal, "cannot encode an empty image as PNG");
  if (image.type() == image::PixelType::UInt8)
    return image::encode_png(image.data(), image.width(), image.height(), image.channels());
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(image.width()) * image.height() *
                                  image.channels());
  std::size_t i = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      for (int c = 0; c < image.channels(); ++c) bytes[i++] = to_byte(image.get(x, y, c));
  return image::encode_png(bytes.data(), image.width(), image.height(), image.channels());
}

}  // namespace pathcast::plot
