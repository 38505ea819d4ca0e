#include "plot/plot_svg.h"

#include <fmt/format.h>

#include <cmath>

#include "plot/plot_raster.h"  // shared chrome sizes and arrow heads

namespace pathcast::plot {
namespace {

std::string hex(Rgb c) {
  auto b = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  return fmt::format("#{:02x}{:02x}{:02x}", b(c.r), b(c.g), b(c.b));
}

// Two decimals: a hundredth of a pixel is below anything a renderer shows.
std::string num(double v) {
  std::string s = fmt::format("{:.2f}", v);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

void line(std::string& out, Point2 a, Point2 b) {
  out += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"/>\n", num(a.x), num(a.y), num(b.x),
                     num(b.y));
}

void arrow(std::string& out, Point2 from, Point2 tip, Rgb colour) {
  const ArrowHead h = arrow_head(from, tip);
  out += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"{}\"/>",
                     num(from.x), num(from.y), num(h.shaft_end.x), num(h.shaft_end.y), hex(colour),
                     num(kArrowWidth));
  out += fmt::format("<polygon points=\"{},{} {},{} {},{}\" fill=\"{}\"/>\n", num(h.tip.x), num(h.tip.y),
                     num(h.left.x), num(h.left.y), num(h.right.x), num(h.right.y), hex(colour));
}

const char* anchor_name(Anchor a) {
  return a == Anchor::Start ? "start" : a == Anchor::Middle ? "middle" : "end";
}

}  // namespace

std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

std::string render_plot_svg(const Plot& plot, const PlotLayout& L, const PlotStyle& style) {
  std::string o;
  o += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o += fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\" font-family=\"DejaVu Sans, Verdana, sans-serif\">\n",
      L.width, L.height);
  if (!plot.title.empty()) o += "<title>" + xml_escape(plot.title) + "</title>\n";
  const int pad = static_cast<int>(std::ceil(style.line_width));
  o += fmt::format(
      "<defs><clipPath id=\"plot-area\"><rect x=\"{}\" y=\"{}\" width=\"{}\" "
      "height=\"{}\"/></clipPath></defs>\n",
      num(L.left - pad), num(L.top - pad), num(L.right - L.left + 2 * pad + 1),
      num(L.bottom - L.top + 2 * pad + 1));
  o += fmt::format("<rect width=\"{}\" height=\"{}\" fill=\"{}\"/>\n", L.width, L.height, hex(kBackground));

  o += fmt::format("<g class=\"grid\" stroke=\"{}\" stroke-width=\"{}\">\n", hex(kGridColour),
                   num(kGridWidth));
  for (double v : L.x_ticks) line(o, {crisp(L.px(v)), L.top}, {crisp(L.px(v)), L.bottom});
  for (double v : L.y_ticks) line(o, {L.left, crisp(L.py(v))}, {L.right, crisp(L.py(v))});
  o += "</g>\n";
  o += fmt::format("<g class=\"ticks\" stroke=\"{}\" stroke-width=\"{}\">\n", hex(kFrameColour),
                   num(kGridWidth));
  for (double v : L.x_ticks) line(o, {crisp(L.px(v)), L.bottom}, {crisp(L.px(v)), L.bottom + L.tick_length});
  for (double v : L.y_ticks) line(o, {L.left - L.tick_length, crisp(L.py(v))}, {L.left, crisp(L.py(v))});
  o += "</g>\n";
  if (!plot.markers.empty()) {
    o += fmt::format("<g class=\"markers\" stroke=\"{}\" stroke-width=\"{}\" stroke-dasharray=\"{} {}\">\n",
                     hex(kMarkerColour), num(kMarkerWidth), num(kMarkerDash.on), num(kMarkerDash.off));
    for (const VerticalMarker& m : plot.markers)
      line(o, {crisp(L.px(m.x)), L.top}, {crisp(L.px(m.x)), L.bottom});
    o += "</g>\n";
  }
  o += fmt::format(
      "<rect class=\"frame\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"{}\"/>\n",
      num(crisp(L.left)), num(crisp(L.top)), num(crisp(L.right) - crisp(L.left)),
      num(crisp(L.bottom) - crisp(L.top)), hex(kFrameColour));

  o += "<g clip-path=\"url(#plot-area)\">\n";
  for (const Series& s : plot.series) {
    o += fmt::format(
        "<polyline class=\"series\" data-name=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\" "
        "stroke-linejoin=\"round\" stroke-linecap=\"round\" points=\"",
        xml_escape(s.name), hex(s.colour), num(style.line_width));
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      const Point2 p = L.map(s.points[i]);
      o += fmt::format("{}{},{}", i ? " " : "", num(p.x), num(p.y));
    }
    o += "\"/>\n";
  }
  for (const ArrowGroup& g : plot.arrow_groups) {
    o += fmt::format("<g class=\"arrows\" data-name=\"{}\">\n", xml_escape(g.name));
    for (const Arrow& a : g.arrows) arrow(o, L.map(a.from), L.map(a.to), g.colour);
    o += "</g>\n";
  }
  for (const PointGroup& g : plot.point_groups) {
    o += fmt::format("<g class=\"points\" data-name=\"{}\" fill=\"{}\" stroke=\"{}\" stroke-width=\"{}\">\n",
                     xml_escape(g.name), hex(g.colour), hex(kBackground), num(kDotRing));
    for (const PointMarker& p : g.points) {
      const Point2 q = L.map(p.at);
      o += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\"/>\n", num(q.x), num(q.y),
                       num(kDotRadius + kDotRing / 2));
    }
    o += "</g>\n";
  }
  o += "</g>\n";

  o += "<g class=\"legend\">\n";
  for (const LegendSwatch& s : L.swatches) {
    switch (s.kind) {
      case SwatchKind::Line:
        o += fmt::format(
            "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"{}\" "
            "stroke-linecap=\"round\"/>\n",
            num(s.x0 + 2), num(s.y), num(s.x1 - 2), num(s.y), hex(s.colour), num(style.line_width));
        break;
      case SwatchKind::Arrow:
        arrow(o, {s.x0 + 2, s.y}, {s.x1 - 2, s.y}, s.colour);
        break;
      case SwatchKind::Dot:
        o += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\"/>\n", num(0.5 * (s.x0 + s.x1)),
                         num(s.y), num(kDotRadius), hex(s.colour));
        break;
    }
  }
  o += "</g>\n";

  for (const TextItem& t : L.texts) {
    std::string extra;
    if (t.vertical) extra += fmt::format(" transform=\"rotate(-90 {} {})\"", num(t.x), num(t.y));
    if (t.halo)
      extra +=
          fmt::format(" stroke=\"{}\" stroke-width=\"3\" stroke-linejoin=\"round\" paint-order=\"stroke\"",
                      hex(kBackground));
    o += fmt::format(
        "<text class=\"{}\" x=\"{}\" y=\"{}\" font-size=\"{}\" fill=\"{}\" text-anchor=\"{}\"{}>{}</text>\n",
        t.role, num(t.x), num(t.y), t.size, hex(t.colour), anchor_name(t.anchor), extra, xml_escape(t.text));
  }
  o += "</svg>\n";
  return o;
}

std::string render_plot_svg(const Plot& plot, const PlotStyle& style) {
  const Font font(style.font_path);
  return render_plot_svg(plot, layout_plot(plot, style, font), style);
}

}  // namespace pathcast::plot
