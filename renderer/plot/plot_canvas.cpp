#include "plot/plot_canvas.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace pathcast::plot {
namespace {

float clamp01(double v) { return static_cast<float>(std::clamp(v, 0.0, 1.0)); }

// Distance from p to segment ab, and the arc-length parameter of the nearest point.
double segment_distance(Point2 p, Point2 a, Point2 b, double* along) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double u = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  u = std::clamp(u, 0.0, 1.0);
  const double cx = a.x + u * dx - p.x, cy = a.y + u * dy - p.y;
  *along = u * std::sqrt(len2);
  return std::sqrt(cx * cx + cy * cy);
}

// Coverage factor of a dash pattern at arc length s, soft over one pixel.
double dash_coverage(const Dash& dash, double s) {
  if (dash.on <= 0) return 1.0;
  const double phase = std::fmod(s, dash.on + dash.off);
  return std::clamp(std::min(phase, dash.on - phase) + 0.5, 0.0, 1.0);
}

}  // namespace

Canvas::Canvas(int width, int height, Rgb background)
    : w_(width),
      h_(height),
      cover_(static_cast<std::size_t>(width) * height, 0.0f),
      clip_{0, 0, width, height} {
  rgb_.resize(static_cast<std::size_t>(width) * height * 3);
  for (std::size_t i = 0; i < rgb_.size(); i += 3) {
    rgb_[i] = background.r;
    rgb_[i + 1] = background.g;
    rgb_[i + 2] = background.b;
  }
}

Canvas::Canvas(const Canvas& source, PixelRect r) {
  r = {std::max(r.x0, 0), std::max(r.y0, 0), std::min(r.x1, source.w_), std::min(r.y1, source.h_)};
  w_ = std::max(0, r.x1 - r.x0);
  h_ = std::max(0, r.y1 - r.y0);
  rgb_.resize(static_cast<std::size_t>(w_) * h_ * 3);
  cover_.assign(static_cast<std::size_t>(w_) * h_, 0.0f);
  clip_ = {0, 0, w_, h_};
  for (int y = 0; y < h_; ++y) std::copy_n(source.row(r.y0 + y) + 3 * r.x0, 3 * w_, row(y));
}

Rgb Canvas::pixel(int x, int y) const {
  const float* p = &rgb_[(static_cast<std::size_t>(y) * w_ + x) * 3];
  return {p[0], p[1], p[2]};
}

void Canvas::set_clip(PixelRect clip) {
  clip_ = {std::max(clip.x0, 0), std::max(clip.y0, 0), std::min(clip.x1, w_), std::min(clip.y1, h_)};
}

void Canvas::blend(int x, int y, Rgb c, float a) {
  if (a <= 0.0f) return;
  float* p = &rgb_[(static_cast<std::size_t>(y) * w_ + x) * 3];
  p[0] += (c.r - p[0]) * a;
  p[1] += (c.g - p[1]) * a;
  p[2] += (c.b - p[2]) * a;
}

void Canvas::fill_rect(double x0, double y0, double x1, double y1, Rgb colour, float opacity) {
  const int ix0 = std::max(clip_.x0, static_cast<int>(std::floor(x0)));
  const int iy0 = std::max(clip_.y0, static_cast<int>(std::floor(y0)));
  const int ix1 = std::min(clip_.x1, static_cast<int>(std::ceil(x1)));
  const int iy1 = std::min(clip_.y1, static_cast<int>(std::ceil(y1)));
  for (int y = iy0; y < iy1; ++y) {
    const double cy = std::min<double>(y + 1, y1) - std::max<double>(y, y0);
    for (int x = ix0; x < ix1; ++x) {
      const double cx = std::min<double>(x + 1, x1) - std::max<double>(x, x0);
      blend(x, y, colour, opacity * clamp01(cx * cy));
    }
  }
}

void Canvas::stroke_polyline(std::span<const Point2> pts, double width, Rgb colour, Dash dash) {
  if (pts.empty()) return;
  const double reach = width / 2 + 1.0;
  PixelRect touched{clip_.x1, clip_.y1, clip_.x0, clip_.y0};
  double s0 = 0.0;  // arc length at the segment's start, for the dash pattern
  const std::size_t segments = pts.size() == 1 ? 1 : pts.size() - 1;  // one point: a dot
  for (std::size_t i = 0; i < segments; ++i) {
    const Point2 a = pts[i], b = pts[std::min(i + 1, pts.size() - 1)];
    const int x0 = std::max(clip_.x0, static_cast<int>(std::floor(std::min(a.x, b.x) - reach)));
    const int y0 = std::max(clip_.y0, static_cast<int>(std::floor(std::min(a.y, b.y) - reach)));
    const int x1 = std::min(clip_.x1, static_cast<int>(std::ceil(std::max(a.x, b.x) + reach)));
    const int y1 = std::min(clip_.y1, static_cast<int>(std::ceil(std::max(a.y, b.y) + reach)));
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        double along = 0;
        const double d = segment_distance({x + 0.5, y + 0.5}, a, b, &along);
        const double c = std::clamp(width / 2 + 0.5 - d, 0.0, 1.0) * dash_coverage(dash, s0 + along);
        float& slot = cover_[static_cast<std::size_t>(y) * w_ + x];
        slot = std::max(slot, static_cast<float>(c));
      }
    touched = {std::min(touched.x0, x0), std::min(touched.y0, y0), std::max(touched.x1, x1),
               std::max(touched.y1, y1)};
    s0 += std::hypot(b.x - a.x, b.y - a.y);
  }
  for (int y = touched.y0; y < touched.y1; ++y)
    for (int x = touched.x0; x < touched.x1; ++x) {
      float& slot = cover_[static_cast<std::size_t>(y) * w_ + x];
      blend(x, y, colour, slot);
      slot = 0.0f;
    }
}

void Canvas::stroke_line(Point2 a, Point2 b, double width, Rgb colour, Dash dash) {
  const Point2 pts[2] = {a, b};
  stroke_polyline(pts, width, colour, dash);
}

void Canvas::fill_circle(Point2 c, double r, Rgb colour) {
  const int x0 = std::max(clip_.x0, static_cast<int>(std::floor(c.x - r - 1)));
  const int y0 = std::max(clip_.y0, static_cast<int>(std::floor(c.y - r - 1)));
  const int x1 = std::min(clip_.x1, static_cast<int>(std::ceil(c.x + r + 1)));
  const int y1 = std::min(clip_.y1, static_cast<int>(std::ceil(c.y + r + 1)));
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      blend(x, y, colour, clamp01(r + 0.5 - std::hypot(x + 0.5 - c.x, y + 0.5 - c.y)));
}

void Canvas::fill_triangle(Point2 a, Point2 b, Point2 c, Rgb colour) {
  // Counter-clockwise in image coordinates keeps every edge's inside positive.
  if ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) < 0) std::swap(b, c);
  const Point2 v[3] = {a, b, c};
  const int x0 = std::max(clip_.x0, static_cast<int>(std::floor(std::min({a.x, b.x, c.x}) - 1)));
  const int y0 = std::max(clip_.y0, static_cast<int>(std::floor(std::min({a.y, b.y, c.y}) - 1)));
  const int x1 = std::min(clip_.x1, static_cast<int>(std::ceil(std::max({a.x, b.x, c.x}) + 1)));
  const int y1 = std::min(clip_.y1, static_cast<int>(std::ceil(std::max({a.y, b.y, c.y}) + 1)));
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      // Signed distance to the nearest edge line, positive inside.
      double inside = 1e30;
      for (int e = 0; e < 3; ++e) {
        const Point2 p = v[e], q = v[(e + 1) % 3];
        const double len = std::hypot(q.x - p.x, q.y - p.y);
        if (len == 0) continue;
        const double s = ((q.x - p.x) * (y + 0.5 - p.y) - (q.y - p.y) * (x + 0.5 - p.x)) / len;
        inside = std::min(inside, s);
      }
      blend(x, y, colour, clamp01(inside + 0.5));
    }
}

void Canvas::draw_text(const TextMask& m, int x, int y, Rgb colour) {
  const int left = x - m.origin_x, top = y - m.origin_y;
  for (int my = std::max(0, clip_.y0 - top); my < m.height && top + my < clip_.y1; ++my)
    for (int mx = std::max(0, clip_.x0 - left); mx < m.width && left + mx < clip_.x1; ++mx)
      blend(left + mx, top + my, colour, m.at(mx, my));
}

image::Raster Canvas::to_image(image::PixelType format) const {
  const bool u8 = format == image::PixelType::UInt8;
  image::Raster img(w_, h_, 3, u8 ? image::PixelType::UInt8 : image::PixelType::Float);
  if (u8) {
    for (std::size_t i = 0; i < rgb_.size(); ++i) img.data()[i] = to_byte(rgb_[i]);
  } else {
    std::memcpy(img.data(), rgb_.data(), rgb_.size() * sizeof(float));
  }
  return img;
}

}  // namespace pathcast::plot
