#include "path/retiming.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "path/metrics_quadrature.h"

namespace pathcast::path {

namespace {

constexpr int kPoints = 8;  // Gauss–Legendre nodes per part
constexpr int kMinParts = 8, kMaxParts = 1024;
constexpr double kTableTolerance = 1e-13;  // relative, between a table and the doubled one
constexpr double kSolveTolerance = 1e-12;  // of the segment length
constexpr double kStillSpeed = 1e-9;       // of the segment's mean speed: u = 0 (see keyed_time_jet)

const GaussLegendre& rule() {
  static const GaussLegendre r(kPoints);
  return r;
}

// Smootherstep r(x) = 10x³ − 15x⁴ + 6x⁵ (the ramp's speed fraction), its
// integral R(x) = 2.5x⁴ − 3x⁵ + x⁶ (R(1) = 1/2) and r', r''.
double ramp_integral(double x) { return x * x * x * x * (2.5 + x * (-3.0 + x)); }
double ramp(double x) { return x * x * x * (10.0 + x * (-15.0 + 6.0 * x)); }
double ramp_d1(double x) { return 30.0 * x * x * (1.0 - x) * (1.0 - x); }
double ramp_d2(double x) { return x * (60.0 + x * (-180.0 + 120.0 * x)); }

// Root of a monotone increasing f in [lo, hi] (f(lo) ≤ 0 ≤ f(hi)) from x:
// Newton's method, bisection whenever a step would leave the bracket.
template <class F>
double bracketed_newton(F f_df, double lo, double hi, double x, double tolerance) {
  for (int iter = 0; iter < 100; ++iter) {
    const auto [f, df] = f_df(x);
    if (std::abs(f) <= tolerance) return x;
    (f < 0.0 ? lo : hi) = x;
    double next = df > 0.0 ? x - f / df : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == x || hi - lo <= 4e-16 * (std::abs(lo) + std::abs(hi))) return next;
    x = next;
  }
  return x;
}

}  // namespace

Retiming::Retiming(const KeyCurve<glm::dvec3>& position, const std::vector<double>& times, bool loop,
                   Ease ease) {
  const int m = position.segment_count();
  if (static_cast<int>(times.size()) != m + 1)
    throw std::invalid_argument("Retiming: one time per segment end");
  segments_.resize(m);
  for (int i = 0; i < m; ++i) {
    Segment& s = segments_[i];
    s.t0 = times[i];
    s.dt = times[i + 1] - times[i];
    if (position.held(i)) {
      s.cum = {0.0};
      continue;
    }
    // Parts double until the length stops changing (to 1e-13 relative).
    auto table = [&](int parts) {
      std::vector<double> cum(parts + 1, 0.0);
      for (int j = 0; j < parts; ++j) {
        const double a = s.t0 + s.dt * j / parts, b = s.t0 + s.dt * (j + 1) / parts;
        cum[j + 1] = cum[j] + rule().integrate(a, b, [&](double tau) { return speed(position, i, tau); });
      }
      return cum;
    };
    s.cum = table(kMinParts);
    for (int parts = 2 * kMinParts; parts <= kMaxParts; parts *= 2) {
      std::vector<double> finer = table(parts);
      const bool converged = std::abs(finer.back() - s.cum.back()) <= kTableTolerance * finer.back();
      s.cum = std::move(finer);
      if (converged) break;
    }
  }

  // Stretches: runs of segments between position holds (and a loop's seam).
  for (int i = 0; i < m;) {
    if (position.held(i)) {
      ++i;
      continue;
    }
    int last = i;
    while (last + 1 < m && !position.held(last + 1)) ++last;
    Stretch st;
    st.start = times[i];
    st.end = times[last + 1];
    for (int k = i; k <= last; ++k) {
      segments_[k].offset = st.length;
      st.length += segments_[k].cum.back();
    }
    const bool stop_before = loop ? position.held(i > 0 ? i - 1 : m - 1) : (i == 0 || position.held(i - 1));
    const bool stop_after =
        loop ? position.held(last + 1 < m ? last + 1 : 0) : (last == m - 1 || position.held(last + 1));
    st.ease_in = stop_before ? std::max(ease.in, 0.0) : 0.0;
    st.ease_out = stop_after ? std::max(ease.out, 0.0) : 0.0;
    const double span = st.end - st.start;
    if (st.ease_in + st.ease_out > span) {
      const double fit = span / (st.ease_in + st.ease_out);
      st.ease_in *= fit;
      st.ease_out *= fit;
    }
    st.speed = st.length / (span - 0.5 * (st.ease_in + st.ease_out));
    if (st.length > 0.0 && std::isfinite(st.speed)) {  // a curve that never moves keeps its keyed times
      for (int k = i; k <= last; ++k) segments_[k].stretch = static_cast<int>(stretches_.size());
      stretches_.push_back(st);
    }
    i = last + 1;
  }

  retimed_ = times;
  for (int k = 1; k < m; ++k) {
    const Segment& s = segments_[k];
    if (s.stretch >= 0 && segments_[k - 1].stretch == s.stretch)
      retimed_[k] = profile_inverse(stretches_[s.stretch], s.offset);
  }
}

double Retiming::speed(const KeyCurve<glm::dvec3>& position, int seg, double tau) const {
  const Segment& s = segments_[seg];
  return glm::length(position.velocity(seg, (tau - s.t0) / s.dt, tau));
}

double Retiming::cruise_speed(int seg) const {
  const int st = segments_[seg].stretch;
  return st < 0 ? 0.0 : stretches_[st].speed;
}

Retiming::Profile Retiming::profile(const Stretch& st, double t) const {
  const double v = st.speed;
  if (st.ease_in > 0.0 && t - st.start < st.ease_in) {
    const double e = st.ease_in, x = (t - st.start) / e;
    return {v * e * ramp_integral(x), v * ramp(x), v * ramp_d1(x) / e, v * ramp_d2(x) / (e * e)};
  }
  if (st.ease_out > 0.0 && st.end - t < st.ease_out) {
    const double e = st.ease_out, y = (st.end - t) / e;
    return {st.length - v * e * ramp_integral(y), v * ramp(y), -v * ramp_d1(y) / e, v * ramp_d2(y) / (e * e)};
  }
  return {v * (t - st.start - 0.5 * st.ease_in), v, 0.0, 0.0};
}

// The time at which the stretch has travelled s (0 ≤ s ≤ length).
double Retiming::profile_inverse(const Stretch& st, double s) const {
  const double v = st.speed;
  const double tolerance = 1e-14 * st.length;
  auto solve = [&](double lo, double hi) {
    auto f = [&](double t) {
      const Profile p = profile(st, t);
      return std::pair{p.s - s, p.d1};
    };
    return bracketed_newton(f, lo, hi, 0.5 * (lo + hi), tolerance);
  };
  if (s < 0.5 * v * st.ease_in) return solve(st.start, st.start + st.ease_in);
  if (s > st.length - 0.5 * v * st.ease_out) return solve(st.end - st.ease_out, st.end);
  return st.start + 0.5 * st.ease_in + s / v;
}

double Retiming::length_in_part(const KeyCurve<glm::dvec3>& position, int seg, int part, double tau) const {
  const Segment& s = segments_[seg];
  const int parts = static_cast<int>(s.cum.size()) - 1;
  const double a = s.t0 + s.dt * part / parts;
  return s.cum[part] + rule().integrate(a, tau, [&](double x) { return speed(position, seg, x); });
}

double Retiming::arc_length(const KeyCurve<glm::dvec3>& position, int seg, double tau) const {
  const Segment& s = segments_[seg];
  const int parts = static_cast<int>(s.cum.size()) - 1;
  if (parts == 0) return 0.0;
  const int part = std::clamp(static_cast<int>(std::floor((tau - s.t0) / s.dt * parts)), 0, parts - 1);
  return length_in_part(position, seg, part, tau);
}

// The keyed time at which segment seg has travelled s from its start.
double Retiming::solve_tau(const KeyCurve<glm::dvec3>& position, int seg, double s) const {
  const Segment& g = segments_[seg];
  const int parts = static_cast<int>(g.cum.size()) - 1;
  const double total = g.cum.back(), tolerance = kSolveTolerance * total;
  auto boundary = [&](int j) { return j == parts ? g.t0 + g.dt : g.t0 + g.dt * j / parts; };
  if (s <= 0.0 || s >= total) {
    // At or beyond an end (segment_pose slightly outside its segment):
    // Newton on the end part's formula, extended.
    const int part = s <= 0.0 ? 0 : parts - 1;
    double tau = s <= 0.0 ? g.t0 : g.t0 + g.dt;
    for (int iter = 0; iter < 50; ++iter) {
      const double f = length_in_part(position, seg, part, tau) - s, df = speed(position, seg, tau);
      if (std::abs(f) <= tolerance || !(df > 0.0)) break;
      tau -= f / df;
    }
    return tau;
  }
  const int j = std::clamp(
      static_cast<int>(std::upper_bound(g.cum.begin(), g.cum.end(), s) - g.cum.begin()) - 1, 0, parts - 1);
  const double lo = boundary(j), hi = boundary(j + 1);
  const double guess = lo + (hi - lo) * (s - g.cum[j]) / (g.cum[j + 1] - g.cum[j]);
  auto f = [&](double tau) {
    return std::pair{length_in_part(position, seg, j, tau) - s, speed(position, seg, tau)};
  };
  return bracketed_newton(f, lo, hi, guess, tolerance);
}

double Retiming::keyed_time(const KeyCurve<glm::dvec3>& position, int seg, double t) const {
  const Segment& g = segments_[seg];
  if (g.stretch < 0) return t;
  return solve_tau(position, seg, profile(stretches_[g.stretch], t).s - g.offset);
}

Jet Retiming::keyed_time_jet(const KeyCurve<glm::dvec3>& position, int seg, double t) const {
  const Segment& g = segments_[seg];
  if (g.stretch < 0) return Jet(t, 1.0, 0.0, 0.0);
  const Stretch& st = stretches_[g.stretch];
  double tau = keyed_time(position, seg, t);
  const double still = kStillSpeed * g.cum.back() / g.dt;
  if (speed(position, seg, tau) <= still) {
    // The keyed curve stands still here (a key next to a hold: its Bézier
    // velocity is 0), so dτ/dt = σ'/u is 0/0 or infinite. Take the limit
    // from inside the segment: 1e-10 of its keyed span in, where the series
    // below is well conditioned again.
    const bool at_end = tau - g.t0 > 0.5 * g.dt;
    tau = at_end ? g.t0 + g.dt * (1.0 - 1e-10) : g.t0 + g.dt * 1e-10;
    t = profile_inverse(st, g.offset + arc_length(position, seg, tau));
  }
  const CurveDerivatives<glm::dvec3> d = position.derivatives(seg, (tau - g.t0) / g.dt, tau);
  const double u = glm::length(d.d1);
  const double u1 = glm::dot(d.d1, d.d2) / u;
  const double u2 = (glm::dot(d.d2, d.d2) + glm::dot(d.d1, d.d3) - u1 * u1) / u;
  const Profile p = profile(st, t);
  // s(τ(t)) = σ(t), order by order (Taylor coefficients σ_k = σ^(k)/k!).
  const double s1 = p.d1, s2 = p.d2 / 2.0, s3 = p.d3 / 6.0;
  const double a1 = s1 / u;
  const double a2 = (s2 - 0.5 * u1 * a1 * a1) / u;
  const double a3 = (s3 - u1 * a1 * a2 - u2 * a1 * a1 * a1 / 6.0) / u;
  return Jet(tau, a1, a2, a3);
}

}  // namespace pathcast::path
