#include "plot/plot_layout.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "plot/plot_ticks.h"

namespace pathcast::plot {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Range {
  double lo = kInf, hi = -kInf;
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
  double span() const { return hi - lo; }
};

// The data's range along one axis (`&Point2::x` or `&Point2::y`); vertical
// markers stand at an x only.
Range extent(const Plot& p, double Point2::*axis) {
  Range r;
  for (const Series& s : p.series)
    for (const Point2& q : s.points) r.add(q.*axis);
  if (axis == &Point2::x)
    for (const VerticalMarker& m : p.markers) r.add(m.x);
  for (const PointGroup& g : p.point_groups)
    for (const PointMarker& m : g.points) r.add(m.at.*axis);
  for (const ArrowGroup& g : p.arrow_groups)
    for (const Arrow& a : g.arrows) r.add(a.from.*axis), r.add(a.to.*axis);
  return r;
}

// A non-empty, non-degenerate range (a flat curve still gets an axis).
Range settle(Range r, const Axis& axis) {
  if (r.empty()) r = {0.0, 1.0};
  if (axis.include_zero) r.lo = std::min(r.lo, 0.0), r.hi = std::max(r.hi, 0.0);
  if (r.span() <= 1e-12 * std::max(1.0, std::abs(r.hi))) {
    const double pad = r.hi != 0.0 ? 0.5 * std::abs(r.hi) : 1.0;
    if (axis.include_zero && r.lo == 0.0)
      r.hi += pad;
    else
      r.lo -= pad, r.hi += pad;
  }
  return r;
}

// Ticks for one axis, widening the range to whole steps when asked.
void fit_axis(Range& r, const Axis& axis, double pixels, double px_per_interval, double* step,
              std::vector<double>* ticks) {
  const int intervals = std::max(2, static_cast<int>(pixels / px_per_interval));
  *step = nice_step(r.lo, r.hi, intervals);
  if (axis.nice_bounds) {
    r.lo = std::floor(r.lo / *step + 1e-9) * *step;
    r.hi = std::ceil(r.hi / *step - 1e-9) * *step;
  }
  *ticks = ticks_in(r.lo, r.hi, *step);
}

// Stretches the range of one axis so that both have the same px per unit,
// keeping each centred (the top-down plot must not distort the path).
void equalise(Range& x, Range& y, double width, double height) {
  const double scale = std::min(width / x.span(), height / y.span());
  const double cx = 0.5 * (x.lo + x.hi), cy = 0.5 * (y.lo + y.hi);
  const double hx = 0.5 * width / scale, hy = 0.5 * height / scale;
  x = {cx - hx, cx + hx};
  y = {cy - hy, cy + hy};
}

struct LegendEntry {
  SwatchKind kind;
  Rgb colour;
  std::string label;
};

std::vector<LegendEntry> legend_entries(const Plot& p) {
  std::vector<LegendEntry> e;
  for (const Series& s : p.series)
    if (s.in_legend && !s.name.empty()) e.push_back({SwatchKind::Line, s.colour, s.name});
  for (const ArrowGroup& g : p.arrow_groups)
    if (!g.name.empty()) e.push_back({SwatchKind::Arrow, g.colour, g.name});
  for (const PointGroup& g : p.point_groups)
    if (!g.name.empty()) e.push_back({SwatchKind::Dot, g.colour, g.name});
  return e;
}

constexpr double kSwatchWidth = 26, kSwatchGap = 7, kEntryGap = 20;

// Greedy word wrap: lines no wider than `width` (a single over-long word
// keeps its own line).
std::vector<std::string> wrap(const std::string& text, int size, double width, const Font& font) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t space = text.find(' ', i);
    const std::string word = text.substr(i, space == std::string::npos ? std::string::npos : space - i);
    i = space == std::string::npos ? text.size() : space + 1;
    const std::string candidate = line.empty() ? word : line + " " + word;
    if (!line.empty() && font.width(candidate, size) > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = candidate;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

double cap(int size) { return kCapHeightEm * size; }

}  // namespace

double PlotLayout::px(double x) const {
  const double u = (x - x_lo) / (x_hi - x_lo);
  return x_inverted ? right - u * (right - left) : left + u * (right - left);
}

double PlotLayout::py(double y) const {
  const double u = (y - y_lo) / (y_hi - y_lo);
  return y_inverted ? top + u * (bottom - top) : bottom - u * (bottom - top);
}

namespace {

// Horizontal layout depends on the y tick labels' width, which (with equal
// aspect) depends on the ranges: two passes settle it. Sets L's left edge,
// ranges, steps and ticks (its top, bottom and right are set).
void fit_axes(const Plot& plot, const PlotStyle& st, const Font& font, PlotLayout& L) {
  const double m = st.margin;
  const double y_label_w = (!st.compact && !plot.y.label.empty()) ? st.label_px * 1.5 : 0.0;
  double tick_label_w = font.width("0.0", st.tick_px);
  const Range x0 = settle(extent(plot, &Point2::x), plot.x), y0 = settle(extent(plot, &Point2::y), plot.y);
  Range xr, yr;
  for (int pass = 0; pass < 2; ++pass) {
    L.left = m + y_label_w + tick_label_w + L.tick_length + 5;
    const double pw = L.right - L.left, ph = L.bottom - L.top;
    xr = x0;
    yr = y0;
    Axis xa = plot.x, ya = plot.y;
    if (plot.equal_aspect) {
      const double pad = 0.06 * std::max(xr.span(), yr.span());
      xr = {xr.lo - pad, xr.hi + pad};
      yr = {yr.lo - pad, yr.hi + pad};
      equalise(xr, yr, pw, ph);
      xa.nice_bounds = ya.nice_bounds = false;  // widening would break the aspect
    }
    fit_axis(xr, xa, pw, 100, &L.x_step, &L.x_ticks);
    fit_axis(yr, ya, ph, st.compact ? 26 : 45, &L.y_step, &L.y_ticks);
    tick_label_w = 0;
    for (double v : L.y_ticks)
      tick_label_w = std::max(tick_label_w, font.width(format_tick(v, L.y_step), st.tick_px));
  }
  L.x_lo = xr.lo, L.x_hi = xr.hi, L.y_lo = yr.lo, L.y_hi = yr.hi;
}

struct LegendRows {
  std::vector<std::vector<std::size_t>> rows;  // entry indices per row
  std::vector<double> entry_width;             // swatch, gap and label of each entry
};

// The legend's entries in rows no wider than `width`.
LegendRows legend_rows(const std::vector<LegendEntry>& entries, const PlotStyle& st, const Font& font,
                       double width) {
  LegendRows out;
  auto& rows = out.rows;
  auto& entry_width = out.entry_width;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    entry_width.push_back(kSwatchWidth + kSwatchGap + font.width(entries[i].label, st.legend_px));
    double used = 0;
    if (!rows.empty())
      for (std::size_t j : rows.back()) used += entry_width[j] + kEntryGap;
    if (rows.empty() || used + entry_width[i] > width) rows.emplace_back();
    rows.back().push_back(i);
  }
  return out;
}

}  // namespace

PlotLayout layout_plot(const Plot& plot, const PlotStyle& st, const Font& font) {
  PlotLayout L;
  L.width = st.width;
  L.height = st.height;
  L.x_inverted = plot.x.inverted;
  L.y_inverted = plot.y.inverted;
  const double W = st.width, H = st.height, m = st.margin;

  // Legend rows, wrapped to the width available.
  const std::vector<LegendEntry> entries = legend_entries(plot);
  const LegendRows legend = legend_rows(entries, st, font, W - 2 * m);
  const std::vector<std::vector<std::size_t>>& rows = legend.rows;
  const std::vector<double>& entry_width = legend.entry_width;
  const double legend_row_h = st.legend_px * (st.compact ? 1.35 : 1.6);
  if (st.compact) L.tick_length = 3;

  // Vertical stack, top down and bottom up.
  // Title and subtitle start at the left margin and wrap to the width.
  double top = m;
  std::vector<std::pair<std::string, double>> title_lines, subtitle_lines;  // text, baseline
  if (!st.compact && !plot.title.empty())
    for (std::string& s : wrap(plot.title, st.title_px, W - 2 * m, font)) {
      title_lines.emplace_back(std::move(s), top + cap(st.title_px));
      top += st.title_px * 1.3;
    }
  if (!st.compact && !plot.subtitle.empty()) {
    top += 2;
    for (std::string& s : wrap(plot.subtitle, st.subtitle_px, W - 2 * m, font)) {
      subtitle_lines.emplace_back(std::move(s), top + cap(st.subtitle_px));
      top += st.subtitle_px * 1.35;
    }
  }
  double legend_top = 0;
  const bool head_row = st.compact && !plot.y.label.empty();
  legend_top = top;
  top += std::max<std::size_t>(rows.size(), head_row ? 1 : 0) * legend_row_h;
  const bool marker_labels =
      !st.compact && std::any_of(plot.markers.begin(), plot.markers.end(),
                                 [](const VerticalMarker& v) { return !v.label.empty(); });
  if (marker_labels) top += st.marker_px * 1.5;
  L.top = top + 2;
  double bottom = H - m;
  if (!st.compact && !plot.x.label.empty()) bottom -= st.label_px * 1.5;
  const double tick_base_offset = L.tick_length + (st.compact ? 3 : 4) + cap(st.tick_px);
  L.bottom = bottom - tick_base_offset - kDescentEm * st.tick_px - (st.compact ? 1 : 2);
  L.right = W - m - (st.compact ? 0 : 10);  // room for the last x tick label

  fit_axes(plot, st, font, L);

  auto text = [&](std::string s, double x, double y, int size, Rgb c, Anchor a, std::string role) {
    TextItem t;
    t.text = std::move(s), t.x = x, t.y = y, t.size = size, t.colour = c, t.anchor = a,
    t.role = std::move(role);
    L.texts.push_back(std::move(t));
    return &L.texts.back();
  };

  for (auto& [s, base] : title_lines) text(s, m, base, st.title_px, kTextColour, Anchor::Start, "title");
  for (auto& [s, base] : subtitle_lines)
    text(s, m, base, st.subtitle_px, kTickTextColour, Anchor::Start, "subtitle");

  // Legend rows, right-aligned to the plot area.
  for (std::size_t r = 0; r < rows.size(); ++r) {
    double total = -kEntryGap;
    for (std::size_t i : rows[r]) total += entry_width[i] + kEntryGap;
    double x = L.right - total;
    const double cy = legend_top + (r + 0.5) * legend_row_h;
    for (std::size_t i : rows[r]) {
      L.swatches.push_back({entries[i].kind, entries[i].colour, x, x + kSwatchWidth, cy});
      text(entries[i].label, x + kSwatchWidth + kSwatchGap, cy + cap(st.legend_px) / 2, st.legend_px,
           kTextColour, Anchor::Start, "legend");
      x += entry_width[i] + kEntryGap;
    }
  }
  if (head_row)
    text(plot.y.label, L.left, legend_top + 0.5 * legend_row_h + cap(st.label_px) / 2, st.label_px,
         kTextColour, Anchor::Start, "axis-label");

  // Tick labels; in compact mode the x label ends the tick row instead.
  const double tick_base = L.bottom + tick_base_offset;
  double x_label_start = kInf;
  if (st.compact && !plot.x.label.empty()) {
    text(plot.x.label, L.right, tick_base, st.label_px, kTextColour, Anchor::End, "axis-label");
    x_label_start = L.right - font.width(plot.x.label, st.label_px) - 10;
  }
  for (double v : L.x_ticks) {
    const std::string s = format_tick(v, L.x_step);
    const double x = L.px(v), half = font.width(s, st.tick_px) / 2;
    if (x + half > x_label_start || x - half < 0 || x + half > W) continue;
    text(s, x, tick_base, st.tick_px, kTickTextColour, Anchor::Middle, "tick");
  }
  for (double v : L.y_ticks)
    text(format_tick(v, L.y_step), L.left - L.tick_length - 4, L.py(v) + cap(st.tick_px) / 2, st.tick_px,
         kTickTextColour, Anchor::End, "tick");

  if (!st.compact && !plot.x.label.empty())
    text(plot.x.label, 0.5 * (L.left + L.right), H - m - kDescentEm * st.label_px, st.label_px, kTextColour,
         Anchor::Middle, "axis-label");
  if (!st.compact && !plot.y.label.empty())
    text(plot.y.label, m + cap(st.label_px), 0.5 * (L.top + L.bottom), st.label_px, kTextColour,
         Anchor::Middle, "axis-label")
        ->vertical = true;

  // Marker labels above the frame; one that would overlap its left
  // neighbour is dropped (keys closer than a label's width).
  if (marker_labels) {
    double last_end = -kInf;
    for (const VerticalMarker& v : plot.markers) {
      if (v.label.empty()) continue;
      const double x = L.px(v.x), half = font.width(v.label, st.marker_px) / 2;
      if (x - half < last_end + 4 || x - half < 0 || x + half > W) continue;
      text(v.label, x, L.top - 6, st.marker_px, kTickTextColour, Anchor::Middle, "marker");
      last_end = x + half;
    }
  }

  for (const PointGroup& g : plot.point_groups)
    for (const PointMarker& p : g.points)
      if (!p.label.empty()) {
        const Point2 q = L.map(p.at);
        text(p.label, q.x + 7, q.y - 7, st.marker_px, kTextColour, Anchor::Start, "point-label")->halo = true;
      }
  return L;
}

}  // namespace pathcast::plot
