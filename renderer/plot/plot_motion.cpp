#include "plot/plot_motion.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace pathcast::plot {
namespace {

using path::CameraPath;
using path::Side;

double quantity_at(const CameraPath& p, double t, Side side, MotionQuantity q) {
  const path::Motion m = p.motion_at(t, side);
  return glm::length(q == MotionQuantity::AngularSpeed ? m.omega : m.alpha);
}

struct SampleTime {
  double t;
  Side side;
};

// Every time the curves are sampled at: the even grid, the keys' one-sided
// limits, and nothing of the grid closer to a key than a millionth of the
// duration (it would be a needless sliver next to the step).
std::vector<SampleTime> sample_times(const CameraPath& p, int samples) {
  const double t0 = p.start_time(), t1 = p.end_time(), eps = 1e-6 * (t1 - t0);
  std::vector<double> keys;
  for (int i = 1; i < p.segment_count(); ++i) keys.push_back(p.key_time(i));
  std::vector<SampleTime> out;
  const int n = std::max(2, samples);
  for (int j = 0; j < n; ++j) {
    const double t = j == n - 1 ? t1 : t0 + (t1 - t0) * j / (n - 1);
    const bool near_key =
        std::any_of(keys.begin(), keys.end(), [&](double k) { return std::abs(t - k) < eps; });
    if (!near_key) out.push_back({t, j == n - 1 ? Side::Left : Side::Right});
  }
  for (double k : keys) out.push_back({k, Side::Left}), out.push_back({k, Side::Right});
  std::stable_sort(out.begin(), out.end(), [](const SampleTime& a, const SampleTime& b) {
    return a.t < b.t || (a.t == b.t && a.side == Side::Left && b.side == Side::Right);
  });
  return out;
}

void add_key_markers(Plot& plot, const CameraPath& p) {
  const int keys = static_cast<int>(p.spec().keys.size());
  for (int i = 0; i <= p.segment_count(); ++i)
    plot.markers.push_back({p.key_time(i), fmt::format("key {}", i % keys)});
}

}  // namespace

std::vector<Point2> sample_motion_curve(const CameraPath& p, MotionQuantity q, int samples) {
  std::vector<Point2> pts;
  for (const SampleTime& s : sample_times(p, samples)) pts.push_back({s.t, quantity_at(p, s.t, s.side, q)});
  return pts;
}

Plot motion_plot(std::span<const NamedPath> paths, MotionQuantity q, int samples) {
  Plot plot;
  const bool speed = q == MotionQuantity::AngularSpeed;
  plot.title = speed ? "Angular speed |ω(t)|" : "Angular acceleration |α(t)|";
  plot.subtitle =
      speed ? "Both one-sided limits are drawn at each key: a vertical step is a jump in angular velocity"
            : "A vertical step is a jump in angular acceleration; a jump in ω itself is an impulse in α "
              "and is not drawn";
  plot.x = {"time (s)", false, false, false};
  plot.y = {speed ? "|ω| (rad/s)" : "|α| (rad/s²)", true, true, false};
  for (std::size_t i = 0; i < paths.size(); ++i)
    plot.series.push_back(
        {paths[i].name, series_colour(i), sample_motion_curve(paths[i].path, q, samples), true});
  if (!paths.empty()) add_key_markers(plot, paths.front().path);
  return plot;
}

Plot topdown_plot(std::span<const NamedPath> paths, int samples) {
  Plot plot;
  plot.title = "Top view (looking down −Y)";
  plot.x = {"x (scene units)", false, false, false};
  plot.y = {"z (scene units)", false, false, true};
  plot.equal_aspect = true;
  if (paths.empty()) return plot;

  // Position curves; one that every path shares is drawn once, in grey.
  std::vector<std::vector<Point2>> curves;
  double x_lo = 1e300, x_hi = -1e300, z_lo = 1e300, z_hi = -1e300;
  for (const NamedPath& np : paths) {
    std::vector<Point2>& c = curves.emplace_back();
    for (const auto& s : sample_times(np.path, samples)) {
      const glm::dvec3 p = np.path.pose_at(s.t).position;
      c.push_back({p.x, p.z});
      x_lo = std::min(x_lo, p.x), x_hi = std::max(x_hi, p.x), z_lo = std::min(z_lo, p.z),
      z_hi = std::max(z_hi, p.z);
    }
  }
  const bool shared = std::all_of(curves.begin(), curves.end(), [&](const std::vector<Point2>& c) {
    if (c.size() != curves[0].size()) return false;
    for (std::size_t j = 0; j < c.size(); ++j)
      if (std::abs(c[j].x - curves[0][j].x) > 1e-9 || std::abs(c[j].y - curves[0][j].y) > 1e-9) return false;
    return true;
  });
  if (shared) {
    plot.series.push_back({fmt::format("position ({})", path::to_string(paths[0].path.position_method())),
                           rgb8(0x55, 0x55, 0x55), curves[0], true});
  } else {
    for (std::size_t i = 0; i < paths.size(); ++i)
      plot.series.push_back({paths[i].name + " position", series_colour(i), curves[i], true});
  }

  // View arrows: long enough to read (7 % of the path's extent), scaled by
  // the horizontal part of the view so looking down shows as a short arrow.
  const double extent = std::max({x_hi - x_lo, z_hi - z_lo, 1e-9});
  const double length = 0.07 * extent;
  int stride = 1;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const CameraPath& p = paths[i].path;
    stride = std::max(1, (p.frame_count() + 29) / 30);  // at most ~30 arrows per path
    ArrowGroup g{paths[i].name + " view", series_colour(i), {}};
    for (int k = 0; k < p.frame_count(); k += stride) {
      const path::Pose pose = p.pose_at(p.frame_time(k));
      const glm::dvec3 f = pose.orientation * glm::dvec3(0.0, 0.0, -1.0);
      g.arrows.push_back({{pose.position.x, pose.position.z},
                          {pose.position.x + length * f.x, pose.position.z + length * f.z}});
    }
    plot.arrow_groups.push_back(std::move(g));
  }
  plot.subtitle =
      fmt::format("Arrows: view direction every {} frame{}, shortened as the camera looks up or down", stride,
                  stride == 1 ? "" : "s");

  PointGroup keys{"keys", rgb8(0x22, 0x22, 0x22), {}};
  const auto& spec_keys = paths[0].path.spec().keys;
  for (std::size_t i = 0; i < spec_keys.size(); ++i)
    keys.points.push_back({{spec_keys[i].position.x, spec_keys[i].position.z}, fmt::format("{}", i)});
  plot.point_groups.push_back(std::move(keys));
  return plot;
}

}  // namespace pathcast::plot
