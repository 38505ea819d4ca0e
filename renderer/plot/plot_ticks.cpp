#include "plot/plot_ticks.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace pathcast::plot {

double nice_step(double lo, double hi, int max_intervals) {
  const double span = hi - lo;
  const double raw = span / std::max(1, max_intervals);
  double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  // Walk 1, 2, 5, 10, ... from just below the raw step: the first that fits wins.
  for (int guard = 0; guard < 8; ++guard) {
    for (double m : {1.0, 2.0, 5.0}) {
      const double step = m * magnitude;
      // 1e-9 relative slack: a span of exactly n steps must count as n.
      if (span / step <= max_intervals * (1.0 + 1e-9)) return step;
    }
    magnitude *= 10.0;
  }
  return 10.0 * magnitude;
}

std::vector<double> ticks_in(double lo, double hi, double step) {
  std::vector<double> ticks;
  const double eps = 1e-9 * step;
  const double first = std::ceil((lo - eps) / step);
  const double last = std::floor((hi + eps) / step);
  for (double k = first; k <= last; k += 1.0) {
    double v = k * step;
    if (std::abs(v) < eps) v = 0.0;  // no "-0" and no 1e-17 at zero
    ticks.push_back(v);
  }
  return ticks;
}

std::string format_tick(double value, double step) {
  // Decimals needed to tell neighbouring ticks apart: 0 for step >= 1.
  const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 12);
  std::string s = fmt::format("{:.{}f}", value, decimals);
  if (s.find_first_not_of("-0.") == std::string::npos && s.front() == '-') s.erase(0, 1);
  return s;
}

}  // namespace pathcast::plot
