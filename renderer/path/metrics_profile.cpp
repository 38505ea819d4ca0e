#include "path/metrics_profile.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pathcast::path {

int SpeedProfile::piece_at(double t) const {
  const auto it = std::upper_bound(breaks.begin(), breaks.end(), t);
  const int piece = static_cast<int>(it - breaks.begin()) - 1;
  return std::clamp(piece, 0, piece_count() - 1);
}

namespace {

// Maximum of s on [a, b] of one piece, assuming one maximum in the bracket.
double golden_max(const SpeedProfile& profile, int piece, double a, double b) {
  const double inv_phi = 0.5 * (std::sqrt(5.0) - 1.0);
  auto s = [&](double t) { return profile.eval(piece, t).speed; };
  double c = b - inv_phi * (b - a), d = a + inv_phi * (b - a);
  double sc = s(c), sd = s(d);
  for (int iter = 0; iter < 80 && b - a > 1e-14 * (1.0 + std::abs(a)); ++iter) {
    if (sc >= sd) {
      b = d;
      d = c;
      sd = sc;
      c = b - inv_phi * (b - a);
      sc = s(c);
    } else {
      a = c;
      c = d;
      sc = sd;
      d = a + inv_phi * (b - a);
      sd = s(d);
    }
  }
  return std::max(sc, sd);
}

}  // namespace

double profile_peak(const SpeedProfile& profile) {
  constexpr int kSamples = 64;
  double peak = 0.0;
  for (int piece = 0; piece < profile.piece_count(); ++piece) {
    const double a = profile.breaks[piece], b = profile.breaks[piece + 1];
    auto time = [&](int k) { return k == kSamples ? b : a + (b - a) * k / kSamples; };
    int best = 0;
    double best_speed = -1.0;
    for (int k = 0; k <= kSamples; ++k) {
      const double s = profile.eval(piece, time(k)).speed;
      if (s > best_speed) best_speed = s, best = k;
    }
    const double lo = time(std::max(best - 1, 0)), hi = time(std::min(best + 1, kSamples));
    peak = std::max({peak, best_speed, golden_max(profile, piece, lo, hi)});
  }
  return peak;
}

double integral_of_squared_d2(const SpeedProfile& profile, const ProfileQuadrature& quadrature) {
  const GaussLegendre rule(quadrature.gauss_points);
  double sum = 0.0;
  for (int piece = 0; piece < profile.piece_count(); ++piece) {
    rule.for_each_node(profile.breaks[piece], profile.breaks[piece + 1], quadrature.subdivisions,
                       [&](double t, double w) {
                         const double d2 = profile.eval(piece, t).d2;
                         sum += w * d2 * d2;
                       });
  }
  return sum;
}

double ldlj(double duration, double peak, double integral_d2_squared) {
  if (!(peak > 0.0) || !(duration > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  const double dimensionless = duration * duration * duration / (peak * peak) * integral_d2_squared;
  // Rounding noise in s'' of a jerk-free profile gives ~1e-30; a real
  // profile scores far above 1e-20 (a minimum-jerk bell: 204.8).
  if (std::abs(dimensionless) < kJerkFreeDimensionlessJerk) return std::numeric_limits<double>::infinity();
  return -std::log(std::abs(dimensionless));
}

double ldlj(const SpeedProfile& profile, const ProfileQuadrature& quadrature) {
  return ldlj(profile.duration(), profile_peak(profile), integral_of_squared_d2(profile, quadrature));
}

SampledProfile sample_profile(const SpeedProfile& profile, double min_rate_hz) {
  const double duration = profile.duration();
  const auto intervals = static_cast<long>(std::max(1.0, std::ceil(duration * min_rate_hz - 1e-9)));
  SampledProfile out;
  out.rate_hz = static_cast<double>(intervals) / duration;
  out.samples.reserve(static_cast<std::size_t>(intervals) + 1);
  for (long k = 0; k <= intervals; ++k) {
    // Integer index over the count, so the last sample lands on end() exactly.
    const double t =
        k == intervals ? profile.end() : profile.start() + duration * static_cast<double>(k) / intervals;
    out.samples.push_back(profile.eval(profile.piece_at(t), t).speed);
  }
  return out;
}

}  // namespace pathcast::path
