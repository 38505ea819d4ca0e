#include "plot/compose_strip.h"

#include <algorithm>
#include <cmath>

#include "plot/plot_raster.h"

namespace pathcast::plot {
namespace {

constexpr double kCursorWidth = 2.0;
constexpr double kCursorDot = 3.5, kCursorDotRing = 1.5;

// Chrome sized to the strip: legible at 90 px, not shouting at 400.
PlotStyle strip_style(int width, int height, const std::string& font_path) {
  PlotStyle s;
  s.width = width;
  s.height = height;
  s.font_path = font_path;
  s.compact = true;
  s.tick_px = std::clamp(static_cast<int>(std::lround(height * 0.11)), 10, 16);
  s.label_px = s.legend_px = s.tick_px + 1;
  s.margin = std::clamp(height * 0.035, 3.0, 10.0);
  s.line_width = std::clamp(height / 60.0, 1.75, 2.5);
  return s;
}

}  // namespace

GraphStrip::GraphStrip(std::span<const NamedPath> paths, int width, int height, const std::string& font_path,
                       int samples) {
  plot_ = motion_plot(paths, MotionQuantity::AngularSpeed, samples);
  plot_.title.clear();
  plot_.subtitle.clear();
  plot_.y.label = "angular speed |ω| (rad/s)";
  for (VerticalMarker& m : plot_.markers) m.label.clear();
  if (!paths.empty()) {
    t0_ = paths.front().path.start_time();
    t1_ = paths.front().path.end_time();
  }
  const PlotStyle style = strip_style(width, height, font_path);
  const Font font(font_path);
  layout_ = layout_plot(plot_, style, font);
  background_ = Canvas(width, height, kBackground);
  draw_plot(background_, plot_, layout_, style, font);
}

double GraphStrip::cursor_x(double t) const { return layout_.px(std::clamp(t, t0_, t1_)); }

PixelRect GraphStrip::cursor_band(double t) const {
  const double x = cursor_x(t), reach = kCursorDot + kCursorDotRing + 1.5;
  return {std::max(0, static_cast<int>(std::floor(x - reach))), 0,
          std::min(width(), static_cast<int>(std::ceil(x + reach))), height()};
}

double GraphStrip::value_at(std::size_t i, double t) const {
  const std::vector<Point2>& p = plot_.series.at(i).points;
  if (p.empty()) return 0.0;
  // First sample strictly after t: at a key this skips both one-sided
  // samples, so the interpolation starts from the right-hand limit.
  const auto after =
      std::upper_bound(p.begin(), p.end(), t, [](double v, const Point2& q) { return v < q.x; });
  if (after == p.begin()) return p.front().y;
  if (after == p.end()) return p.back().y;
  const Point2 a = *(after - 1), b = *after;
  const double h = b.x > a.x ? (t - a.x) / (b.x - a.x) : 1.0;
  return (1 - h) * a.y + h * b.y;
}

Canvas GraphStrip::cursor_patch(double t) const {
  const PixelRect band = cursor_band(t);
  Canvas patch(background_, band);
  const double x = cursor_x(t) - band.x0;
  patch.stroke_line({x, layout_.top}, {x, layout_.bottom}, kCursorWidth, kCursorColour);
  for (std::size_t i = 0; i < plot_.series.size(); ++i) {
    const Point2 c{x, layout_.py(value_at(i, t))};
    patch.fill_circle(c, kCursorDot + kCursorDotRing, kBackground);
    patch.fill_circle(c, kCursorDot, plot_.series[i].colour);
  }
  return patch;
}

}  // namespace pathcast::plot
