#include "path/metrics.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>

namespace pathcast::path {
namespace {

// One kinematic channel: a vector x(t) with its first two derivatives —
// (v, a, j) for position, (ω, α, dα/dt) for orientation.
struct Channel {
  glm::dvec3 x{0.0}, d1{0.0}, d2{0.0};
};
using Select = Channel (*)(const Motion&);

Channel linear(const Motion& m) { return {m.velocity, m.acceleration, m.jerk}; }
Channel angular(const Motion& m) { return {m.omega, m.alpha, m.angular_jerk}; }

// Segment i's motion at t in [key_time(i), key_time(i+1)]: at its ends the
// one-sided limit from inside the segment.
Motion segment_motion(const CameraPath& path, int segment, double t) {
  return path.motion_at(t, t >= path.key_time(segment + 1) ? Side::Left : Side::Right);
}

// s = |x|, s' = x·x'/s, s'' = (|x'|² + x·x'' − s'²)/s. Where s = 0 exactly
// (a hold) the speed and its derivatives are taken as 0.
SpeedDerivatives speed_derivatives(const Channel& c) {
  SpeedDerivatives d;
  d.speed = glm::length(c.x);
  if (!(d.speed > 0.0)) return {};
  d.d1 = glm::dot(c.x, c.d1) / d.speed;
  d.d2 = (glm::dot(c.d1, c.d1) + glm::dot(c.x, c.d2) - d.d1 * d.d1) / d.speed;
  return d;
}

struct ChannelStats {
  std::vector<double> jumps;  // |x(t⁺) − x(t⁻)| per interior key
  double max_jump = 0.0;      // the largest of them
  double max_jump_d1 = 0.0;   // max |x'(t⁺) − x'(t⁻)|
  double rms_d1 = 0.0, rms_d2 = 0.0;
  double integral_speed = 0.0;  // ∫|x| dt
  double peak = 0.0, ldlj = 0.0, sparc = 0.0;
  double peak_d1 = 0.0;  // max |x'|
  double ldlj_sampled = 0.0, sparc_sampled = 0.0;
};

// LDLJ of samples at `rate_hz` by second differences (metrics.h).
double sampled_ldlj(const std::vector<double>& s, double rate_hz) {
  if (s.size() < 3) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (std::size_t k = 1; k + 1 < s.size(); ++k) {
    const double d2 = (s[k + 1] - 2.0 * s[k] + s[k - 1]) * rate_hz * rate_hz;
    sum += d2 * d2 / rate_hz;
  }
  const double span = static_cast<double>(s.size() - 1) / rate_hz;
  return ldlj(span, *std::max_element(s.begin(), s.end()), sum);
}

// One-sided limits at the interior keys (docs/motion.md#smoothness-metrics): on a loop key 0's left
// limit is the end of the closing segment.
struct KeyLimits {
  Motion left, right;
};
std::vector<KeyLimits> interior_limits(const CameraPath& path) {
  std::vector<KeyLimits> limits;
  if (path.is_loop())
    limits.push_back(
        {path.motion_at(path.end_time(), Side::Left), path.motion_at(path.start_time(), Side::Right)});
  for (int i = 1; i < path.segment_count(); ++i) {
    const double t = path.key_time(i);
    limits.push_back({path.motion_at(t, Side::Left), path.motion_at(t, Side::Right)});
  }
  return limits;
}

ChannelStats channel_stats(const CameraPath& path, Select select, const MetricsOptions& options) {
  ChannelStats out;
  for (const auto& key : interior_limits(path)) {
    const Channel l = select(key.left), r = select(key.right);
    out.jumps.push_back(glm::length(r.x - l.x));
    out.max_jump_d1 = std::max(out.max_jump_d1, glm::length(r.d1 - l.d1));
  }
  if (!out.jumps.empty()) out.max_jump = *std::max_element(out.jumps.begin(), out.jumps.end());

  const GaussLegendre rule(options.quadrature.gauss_points);
  double sum_d1 = 0.0, sum_d2 = 0.0, sum_s2 = 0.0;
  for (int i = 0; i < path.segment_count(); ++i) {
    rule.for_each_node(path.key_time(i), path.key_time(i + 1), options.quadrature.subdivisions,
                       [&](double t, double w) {
                         const Channel c = select(segment_motion(path, i, t));
                         const SpeedDerivatives s = speed_derivatives(c);
                         sum_d1 += w * glm::dot(c.d1, c.d1);
                         sum_d2 += w * glm::dot(c.d2, c.d2);
                         sum_s2 += w * s.d2 * s.d2;
                         out.integral_speed += w * s.speed;
                       });
  }
  const double duration = path.end_time() - path.start_time();
  out.rms_d1 = std::sqrt(sum_d1 / duration);
  out.rms_d2 = std::sqrt(sum_d2 / duration);

  SpeedProfile profile;
  for (int i = 0; i <= path.segment_count(); ++i) profile.breaks.push_back(path.key_time(i));
  profile.eval = [&path, select](int piece, double t) {
    return speed_derivatives(select(segment_motion(path, piece, t)));
  };
  out.peak = profile_peak(profile);
  out.ldlj = ldlj(duration, out.peak, sum_s2);
  const SampledProfile sampled = sample_profile(profile, options.sparc_min_rate_hz);
  out.sparc = sparc(sampled.samples, sampled.rate_hz, options.sparc);

  SpeedProfile d1_profile = profile;
  d1_profile.eval = [&path, select](int piece, double t) {
    return SpeedDerivatives{glm::length(select(segment_motion(path, piece, t)).d1), 0.0, 0.0};
  };
  out.peak_d1 = profile_peak(d1_profile);

  // As seen at the frame rate: samples across keys, right limits at keys.
  const double rate = options.seen_rate_hz > 0.0 ? options.seen_rate_hz : path.fps();
  const auto last = static_cast<long>(std::floor(duration * rate + 1e-9));
  std::vector<double> seen;
  seen.reserve(static_cast<std::size_t>(last) + 1);
  for (long k = 0; k <= last; ++k) {
    const double t = path.start_time() + static_cast<double>(k) / rate;
    const Side side = k == last && t >= path.end_time() ? Side::Left : Side::Right;
    seen.push_back(glm::length(select(path.motion_at(t, side)).x));
  }
  out.ldlj_sampled = sampled_ldlj(seen, rate);
  out.sparc_sampled = sparc(seen, rate, options.sparc);
  return out;
}

// What each statistic of a channel is called in the orientation (angular)
// and the position (linear) metrics of metrics.h; null where one of them does
// not report it (no RMS acceleration of the position; the total rotation is
// in degrees, set apart).
struct StatField {
  double ChannelStats::*stat;
  double OrientationMetrics::*angular;
  double PositionMetrics::*linear;
};
constexpr StatField kStatFields[] = {
    {&ChannelStats::max_jump, &OrientationMetrics::max_omega_jump, &PositionMetrics::max_velocity_jump},
    {&ChannelStats::max_jump_d1, &OrientationMetrics::max_alpha_jump, &PositionMetrics::max_accel_jump},
    {&ChannelStats::rms_d1, &OrientationMetrics::rms_angular_accel, nullptr},
    {&ChannelStats::rms_d2, &OrientationMetrics::rms_angular_jerk, &PositionMetrics::rms_jerk},
    {&ChannelStats::ldlj, &OrientationMetrics::ldlj_angular, &PositionMetrics::ldlj_linear},
    {&ChannelStats::sparc, &OrientationMetrics::sparc_angular, &PositionMetrics::sparc_linear},
    {&ChannelStats::integral_speed, nullptr, &PositionMetrics::length},
    {&ChannelStats::peak, &OrientationMetrics::peak_angular_speed, &PositionMetrics::peak_speed},
    {&ChannelStats::peak_d1, &OrientationMetrics::peak_angular_accel, &PositionMetrics::peak_accel},
    {&ChannelStats::ldlj_sampled, &OrientationMetrics::ldlj_angular_sampled,
     &PositionMetrics::ldlj_linear_sampled},
    {&ChannelStats::sparc_sampled, &OrientationMetrics::sparc_angular_sampled,
     &PositionMetrics::sparc_linear_sampled},
};

// The metrics M of a channel's statistics: the table's column for M
// (&StatField::angular or &StatField::linear), and the jumps at the keys.
template <class M>
M copy_stats(const ChannelStats& s, double M::*StatField::*column, std::vector<double> M::*jumps) {
  M m;
  for (const StatField& f : kStatFields)
    if (f.*column) m.*(f.*column) = s.*f.stat;
  m.*jumps = s.jumps;
  return m;
}

}  // namespace

std::vector<double> interior_key_times(const CameraPath& path) {
  std::vector<double> times;
  if (path.is_loop()) times.push_back(path.start_time());
  for (int i = 1; i < path.segment_count(); ++i) times.push_back(path.key_time(i));
  return times;
}

OrientationMetrics orientation_metrics(const CameraPath& path, const MetricsOptions& options) {
  const ChannelStats s = channel_stats(path, angular, options);
  OrientationMetrics m = copy_stats(s, &StatField::angular, &OrientationMetrics::omega_jumps);
  m.method = path.orientation_method();
  m.total_rotation_deg = s.integral_speed * 180.0 / std::numbers::pi;
  return m;
}

PositionMetrics position_metrics(const CameraPath& path, const MetricsOptions& options) {
  const ChannelStats s = channel_stats(path, linear, options);
  PositionMetrics m = copy_stats(s, &StatField::linear, &PositionMetrics::velocity_jumps);
  m.method = path.position_method();
  return m;
}

}  // namespace pathcast::path
