#include "path/metrics_quadrature.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace pathcast::path {
namespace {

// P_n(x) and P_n'(x) by the three-term recurrence (|x| < 1).
std::pair<double, double> legendre(int n, double x) {
  double prev = 1.0, cur = x;
  for (int k = 2; k <= n; ++k) {
    const double next = ((2.0 * k - 1.0) * x * cur - (k - 1.0) * prev) / k;
    prev = cur;
    cur = next;
  }
  if (n == 1) prev = 1.0;  // P_0
  return {cur, n * (x * cur - prev) / (x * x - 1.0)};
}

}  // namespace

// Roots of P_n by Newton's method from Tricomi's first-order guess; weights
// 2 / ((1 - x²) P_n'(x)²). A handful of steps reach full double precision.
GaussLegendre::GaussLegendre(int points) {
  if (points < 1) throw std::invalid_argument("GaussLegendre: need at least one point");
  const int n = points;
  nodes_.resize(n);
  weights_.resize(n);
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    for (int iter = 0; iter < 100; ++iter) {
      const auto [p, dp] = legendre(n, x);
      const double dx = p / dp;
      x -= dx;
      if (std::abs(dx) <= 1e-16) break;
    }
    if (2 * i + 1 == n) x = 0.0;  // the middle root of an odd rule is exactly 0
    const double dp = legendre(n, x).second;
    const double w = 2.0 / ((1.0 - x * x) * dp * dp);
    nodes_[i] = -x;  // the guesses run from near +1 downwards: store ascending
    nodes_[n - 1 - i] = x;
    weights_[i] = weights_[n - 1 - i] = w;
  }
}

}  // namespace pathcast::path
