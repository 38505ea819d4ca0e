// The lecture's polynomial interpolation exercises (Lagrange, Vandermonde).
#include "path/lagrange.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace pathcast::path;

TEST(Lagrange, LectureThreePointExercise) {
  // Through (1, 2), (2, −3), (4, 0.5): l1(3) = −1/3, l2(3) = 1, l3(3) = 1/3.
  const std::vector<double> x{1, 2, 4}, y{2, -3, 0.5};
  const auto w = barycentric_weights(x);
  EXPECT_NEAR(barycentric_eval(x, w, y, 3.0), -3.5, 1e-14);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(barycentric_eval(x, w, y, x[i]), y[i]);
  const auto a = vandermonde_coefficients(x, y);
  EXPECT_NEAR(eval_monomial(a, 3.0), -3.5, 1e-13);
}

TEST(Lagrange, VandermondeAgreesWithBarycentricOnLectureTable) {
  const std::vector<double> x{-1.5, -1, -0.5, 0, 0.5, 1, 1.5};
  const std::vector<double> y{-0.2122, 0, 0.6366, 1, 0.6366, 0, -0.2122};
  const auto w = barycentric_weights(x);
  const auto a = vandermonde_coefficients(x, y);
  for (int i = 0; i <= 300; ++i) {
    const double t = -1.5 + 3.0 * i / 300.0;
    EXPECT_NEAR(eval_monomial(a, t), barycentric_eval(x, w, y, t), 1e-13) << t;
  }
  // The exercise's questions, by exact rational arithmetic on the table.
  EXPECT_NEAR(barycentric_eval(x, w, y, -0.25), 0.9007671875, 1e-13);
  EXPECT_NEAR(barycentric_eval(x, w, y, 1.25), -0.1669453125, 1e-13);
  EXPECT_NEAR(eval_monomial(a, -0.25), 0.9007671875, 1e-13);
  EXPECT_NEAR(eval_monomial(a, 1.25), -0.1669453125, 1e-13);
  // The table is even, so are its interpolant's odd coefficients zero.
  for (int k = 1; k < 7; k += 2) EXPECT_NEAR(a[k], 0.0, 1e-13);
}

TEST(Lagrange, ReproducesPolynomialsAndTheirDerivatives) {
  // A cubic through 5 uneven nodes is reproduced exactly, and so are its
  // derivatives by the differentiation matrix.
  auto p = [](double t) { return 2.0 - t + 0.5 * t * t - 0.25 * t * t * t; };
  auto dp = [](double t) { return -1.0 + t - 0.75 * t * t; };
  auto ddp = [](double t) { return 1.0 - 1.5 * t; };
  const std::vector<double> x{-1.0, -0.2, 0.5, 1.7, 2.0};
  std::vector<double> y;
  for (double t : x) y.push_back(p(t));
  const auto w = barycentric_weights(x);
  const auto d1 = derivative_at_nodes(x, w, y);
  const auto d2 = derivative_at_nodes(x, w, d1);
  const auto d3 = derivative_at_nodes(x, w, d2);
  for (double t : {-0.9, 0.0, 0.5, 1.234, 2.5}) {
    EXPECT_NEAR(barycentric_eval(x, w, y, t), p(t), 1e-13);
    EXPECT_NEAR(barycentric_eval(x, w, d1, t), dp(t), 1e-12);
    EXPECT_NEAR(barycentric_eval(x, w, d2, t), ddp(t), 1e-11);
    EXPECT_NEAR(barycentric_eval(x, w, d3, t), -1.5, 1e-10);
  }
}

TEST(Lagrange, RepeatedNodesAreRejected) {
  EXPECT_THROW(barycentric_weights({0.0, 1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(vandermonde_coefficients({0.0, 1.0, 1.0}, {1, 2, 3}), std::invalid_argument);
}

TEST(Lagrange, FiniteAndContinuousNextToANode) {
  // w_j/(x − x_j) alone overflows to ±inf within ~1e-308 of a node and
  // inf/inf is NaN (found by fuzz_path_loader at t = 4.9e-324 on a 2-key
  // path); the interpolant must stay finite and tend to the node's value.
  const std::vector<double> x{0.0, 1.0, 3.0}, y{2.0, -1.0, 5.0};
  const auto w = barycentric_weights(x);
  for (double node : x)
    for (double dir : {-1.0, 1.0})
      for (double off : {4.9e-324, 1e-310, 1e-300, 1e-200}) {
        const double t = node + dir * off;
        if (t == node) continue;  // rounded back onto the node
        const double v = barycentric_eval(x, w, y, t);
        ASSERT_TRUE(std::isfinite(v)) << t;
        EXPECT_NEAR(v, barycentric_eval(x, w, y, node), 1e-12) << t;
      }
  const double tiny = std::nextafter(0.0, 1.0);
  EXPECT_EQ(barycentric_eval(x, w, y, tiny), 2.0);
}
