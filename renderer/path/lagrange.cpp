#include "path/lagrange.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace pathcast::path {

std::vector<double> barycentric_weights(const std::vector<double>& nodes) {
  std::vector<double> w(nodes.size(), 1.0);
  for (std::size_t j = 0; j < nodes.size(); ++j)
    for (std::size_t k = 0; k < nodes.size(); ++k)
      if (k != j) {
        const double d = nodes[j] - nodes[k];
        if (d == 0.0) throw std::invalid_argument("barycentric_weights: repeated node");
        w[j] /= d;
      }
  return w;
}

std::vector<double> vandermonde_coefficients(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  if (y.size() != n || n == 0) throw std::invalid_argument("vandermonde_coefficients: sizes differ");
  std::vector<std::vector<double>> a(n, std::vector<double>(n + 1));
  for (std::size_t i = 0; i < n; ++i) {
    double p = 1.0;
    for (std::size_t k = 0; k < n; ++k, p *= x[i]) a[i][k] = p;
    a[i][n] = y[i];
  }
  for (std::size_t col = 0; col < n; ++col) {
    std::size_t pivot = col;
    for (std::size_t r = col + 1; r < n; ++r)
      if (std::abs(a[r][col]) > std::abs(a[pivot][col])) pivot = r;
    if (a[pivot][col] == 0.0) throw std::invalid_argument("vandermonde_coefficients: repeated node");
    std::swap(a[col], a[pivot]);
    for (std::size_t r = col + 1; r < n; ++r) {
      const double f = a[r][col] / a[col][col];
      for (std::size_t k = col; k <= n; ++k) a[r][k] -= f * a[col][k];
    }
  }
  std::vector<double> c(n);
  for (std::size_t i = n; i-- > 0;) {
    double s = a[i][n];
    for (std::size_t k = i + 1; k < n; ++k) s -= a[i][k] * c[k];
    c[i] = s / a[i][i];
  }
  return c;
}

double eval_monomial(const std::vector<double>& coefficients, double x) {
  double r = 0.0;
  for (std::size_t k = coefficients.size(); k-- > 0;) r = r * x + coefficients[k];
  return r;
}

}  // namespace pathcast::path
