#include "path/c2_spline.h"

#include <algorithm>
#include <cmath>
#include <glm/mat3x3.hpp>
#include <stdexcept>

#include "path/quaternion.h"

namespace pathcast::path {

namespace {

// v (a body vector at the frame of q_b) seen in the frame of q_a, where
// rel = q_a⁻¹·q_b: rel·v·rel⁻¹.
glm::dvec3 carry(const glm::dquat& rel, const glm::dvec3& v) { return rel * v; }

// Body angular velocity and acceleration of q_i·exp(c(t)) where c has the
// Taylor coefficients (L, c1, c2): ω_b = 2·q⁻¹q', α_b = dω_b/dt.
struct BodyRates {
  glm::dvec3 omega, alpha;
};
BodyRates body_rates(const glm::dvec3& L, const glm::dvec3& c1, const glm::dvec3& c2) {
  const JetVec3 c{Jet(L.x, c1.x, c2.x, 0.0), Jet(L.y, c1.y, c2.y, 0.0), Jet(L.z, c1.z, c2.z, 0.0)};
  const JetQuat e = jet_exp(c);
  const JetQuat de{differentiate(e.w), differentiate(e.x), differentiate(e.y), differentiate(e.z)};
  const JetQuat w = conjugate(e) * de;
  return {2.0 * glm::dvec3(w.x.c[0], w.y.c[0], w.z.c[0]), 2.0 * glm::dvec3(w.x.c[1], w.y.c[1], w.z.c[1])};
}

// Quintic Hermite basis in monomial form: rows p0, v0, a0, p1, v1, a1.
constexpr double kHermite[6][6] = {
    {1, 0, 0, -10, 15, -6}, {0, 1, 0, -6, 8, -3}, {0, 0, 0.5, -1.5, 1.5, -0.5},
    {0, 0, 0, 10, -15, 6},  {0, 0, 0, -4, 7, -3}, {0, 0, 0, 0.5, -1, 0.5},
};

}  // namespace

C2RotationSpline::C2RotationSpline(const std::vector<glm::dquat>& q, const std::vector<double>& times,
                                   const std::vector<bool>& held, bool loop) {
  const int m = static_cast<int>(times.size()) - 1;
  const int n = loop ? m : m + 1;  // distinct keys
  if (m < 1 || static_cast<int>(q.size()) != m + 1 || static_cast<int>(held.size()) != m)
    throw std::invalid_argument("C2RotationSpline: one key and time per segment end");

  std::vector<glm::dvec3> L(m), secant(m);
  std::vector<double> dt(m);
  std::vector<glm::dquat> step(m);  // q_i⁻¹q_{i+1}
  for (int i = 0; i < m; ++i) {
    dt[i] = times[i + 1] - times[i];
    step[i] = glm::conjugate(q[i]) * q[i + 1];
    L[i] = held[i] ? glm::dvec3(0.0) : quat_log(step[i]);
    secant[i] = 2.0 * L[i] / dt[i];
  }

  // Step 1: key rates. Segments around key k (−1: none, an open end).
  auto prev_seg = [&](int k) { return k > 0 ? k - 1 : (loop ? m - 1 : -1); };
  auto next_seg = [&](int k) { return k < m && (loop || k < n - 1) ? k : -1; };
  auto next_key = [&](int k) { return (k + 1) % n; };
  auto prev_key = [&](int k) { return (k + n - 1) % n; };
  std::vector<bool> fixed(n, false);
  for (int k = 0; k < n; ++k) {
    const int p = prev_seg(k), s = next_seg(k);
    fixed[k] = (p >= 0 && held[p]) || (s >= 0 && held[s]);
  }
  omega_.assign(n, glm::dvec3(0.0));
  alpha_.assign(n, glm::dvec3(0.0));
  double scale = 0.0;
  for (const auto& s : secant) scale = std::max(scale, glm::length(s));
  for (int sweep = 0; sweep < 1000; ++sweep) {
    double change = 0.0;
    for (int k = 0; k < n; ++k) {
      if (fixed[k]) continue;
      const int p = prev_seg(k), s = next_seg(k);
      glm::dvec3 rhs(0.0);
      double diag = 0.0;
      if (p >= 0 && s >= 0) {
        rhs = 3.0 * (dt[s] * secant[p] + dt[p] * secant[s]) -
              dt[s] * carry(glm::conjugate(step[p]), omega_[prev_key(k)]) -
              dt[p] * carry(step[s], omega_[next_key(k)]);
        diag = 2.0 * (dt[p] + dt[s]);
      } else if (s >= 0) {  // natural start: 2ω_0 + Rω_1 = 3s_0
        rhs = 3.0 * secant[s] - carry(step[s], omega_[next_key(k)]);
        diag = 2.0;
      } else {  // natural end: Rω_{n−2} + 2ω_{n−1} = 3s_{n−2}
        rhs = 3.0 * secant[p] - carry(glm::conjugate(step[p]), omega_[prev_key(k)]);
        diag = 2.0;
      }
      const glm::dvec3 next = rhs / diag;
      change = std::max(change, glm::length(next - omega_[k]));
      omega_[k] = next;
    }
    if (change <= 1e-16 * scale) break;
  }
  for (int k = 0; k < n; ++k) {
    if (fixed[k]) continue;
    const int p = prev_seg(k), s = next_seg(k);
    if (s >= 0)
      alpha_[k] = (6.0 * secant[s] - 4.0 * omega_[k] - 2.0 * carry(step[s], omega_[next_key(k)])) / dt[s];
    else
      alpha_[k] =
          (-6.0 * secant[p] + 2.0 * carry(glm::conjugate(step[p]), omega_[prev_key(k)]) + 4.0 * omega_[k]) /
          dt[p];
  }

  // Step 2: quintic Hermite segments in the chart of their start key.
  segments_.resize(m);
  for (int i = 0; i < m; ++i) {
    Segment& seg = segments_[i];
    seg.q0 = q[i];
    seg.held = held[i];
    if (held[i]) continue;
    const int a = i, b = (i + 1) % n;
    const double d = dt[i];
    // End rates: solve ω_b = 2J(L)c1 and α_b(c1, c2) for c1, c2 (both linear).
    glm::dmat3 m1, m2;
    for (int j = 0; j < 3; ++j) {
      glm::dvec3 e(0.0);
      e[j] = 1.0;
      m1[j] = body_rates(L[i], e, glm::dvec3(0.0)).omega;
    }
    const glm::dvec3 c1 = glm::inverse(m1) * omega_[b];
    const glm::dvec3 alpha0 = body_rates(L[i], c1, glm::dvec3(0.0)).alpha;
    for (int j = 0; j < 3; ++j) {
      glm::dvec3 e(0.0);
      e[j] = 1.0;
      m2[j] = body_rates(L[i], c1, e).alpha - alpha0;
    }
    const glm::dvec3 c2 = glm::inverse(m2) * (alpha_[b] - alpha0);
    // Hermite data per unit h: c' = Δ·dc/dt, c'' = Δ²·d²c/dt² (= 2Δ²·c2).
    const std::array<glm::dvec3, 6> data = {
        glm::dvec3(0.0), 0.5 * d * omega_[a], 0.5 * d * d * alpha_[a], L[i], d * c1, 2.0 * d * d * c2};
    for (int k = 0; k < 6; ++k) {
      seg.c[k] = glm::dvec3(0.0);
      for (int r = 0; r < 6; ++r) seg.c[k] += kHermite[r][k] * data[r];
    }
  }
}

glm::dquat C2RotationSpline::eval(int seg, double h) const {
  const Segment& s = segments_[seg];
  if (s.held) return s.q0;
  glm::dvec3 c = s.c[5];
  for (int k = 4; k >= 0; --k) c = c * h + s.c[k];
  return s.q0 * quat_exp(c);
}

AngularMotion C2RotationSpline::motion(int seg, const Jet& h) const {
  const Segment& s = segments_[seg];
  if (s.held) return {};
  JetVec3 c{Jet(s.c[5].x), Jet(s.c[5].y), Jet(s.c[5].z)};
  for (int k = 4; k >= 0; --k)
    c = {c.x * h + Jet(s.c[k].x), c.y * h + Jet(s.c[k].y), c.z * h + Jet(s.c[k].z)};
  return angular_motion(s.q0 * jet_exp(c));
}

}  // namespace pathcast::path
