// One global interpolating polynomial through all keys (SPEC §4 `lagrange`,
// the lecture's method, kept to show Runge's phenomenon), in the barycentric
// form, plus the lecture's Vandermonde solve that the tests compare with it.
#pragma once

#include <cstddef>
#include <vector>

namespace pathcast::path {

// Barycentric weights w_j = 1/Π_{k≠j}(x_j − x_k) of distinct nodes.
std::vector<double> barycentric_weights(const std::vector<double>& nodes);

// The interpolant at x (second barycentric form); exactly values[j] at nodes[j].
template <class V>
V barycentric_eval(const std::vector<double>& nodes, const std::vector<double>& weights,
                   const std::vector<V>& values, double x) {
  V num(0.0);
  double den = 0.0;
  for (std::size_t j = 0; j < nodes.size(); ++j) {
    const double d = x - nodes[j];
    if (d == 0.0) return values[j];
    const double c = weights[j] / d;
    num = num + c * values[j];
    den += c;
  }
  return num * (1.0 / den);
}

// The derivative of the interpolant at the nodes, by the differentiation
// matrix D_ij = (w_j/w_i)/(x_i − x_j), D_ii = −Σ_{j≠i} D_ij. The derivative is
// a polynomial of lower degree, so barycentric_eval of these values is exact.
template <class V>
std::vector<V> derivative_at_nodes(const std::vector<double>& nodes, const std::vector<double>& weights,
                                   const std::vector<V>& values) {
  const std::size_t n = nodes.size();
  std::vector<V> out(n, V(0.0));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (j != i) {
        const double dij = (weights[j] / weights[i]) / (nodes[i] - nodes[j]);
        out[i] = out[i] + dij * (values[j] - values[i]);  // row sums of D are 0
      }
  return out;
}

// The lecture's way: solve V·a = y for the monomial coefficients a_0..a_{N−1}
// (Gaussian elimination with partial pivoting).
std::vector<double> vandermonde_coefficients(const std::vector<double>& x, const std::vector<double>& y);
// Σ a_k x^k by Horner's rule.
double eval_monomial(const std::vector<double>& coefficients, double x);

}  // namespace pathcast::path
