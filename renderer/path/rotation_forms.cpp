#include "path/rotation_forms.h"

#include <cmath>
#include <numbers>

namespace pathcast::path {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// cos and sin of half an angle given in degrees, exact at multiples of 90°
// (so a 180° turn gives an exact zero rather than 6e-17, and a 90° turn
// equal components).
void half_angle(double deg, double& c, double& s) {
  const double half = 0.5 * deg;
  const double r = std::remainder(half, 360.0);  // in [-180, 180]
  if (r == 0.0) {
    c = 1.0;
    s = 0.0;
    return;
  }
  if (r == 90.0 || r == -90.0) {
    c = 0.0;
    s = r > 0 ? 1.0 : -1.0;
    return;
  }
  if (r == 180.0 || r == -180.0) {
    c = -1.0;
    s = 0.0;
    return;
  }
  if (std::abs(r) == 45.0 || std::abs(r) == 135.0) {
    const double h = std::sqrt(0.5);
    c = std::abs(r) == 45.0 ? h : -h;
    s = r > 0 ? h : -h;
    return;
  }
  c = std::cos(r * kDegToRad);
  s = std::sin(r * kDegToRad);
}

}  // namespace

glm::dquat quat_from_matrix(const glm::dmat3& m) {
  // GLM is column-major: m[col][row]. R(row, col) below.
  auto R = [&](int row, int col) { return m[col][row]; };
  const double trace = R(0, 0) + R(1, 1) + R(2, 2);
  double w, x, y, z;
  if (trace >= R(0, 0) && trace >= R(1, 1) && trace >= R(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + trace);  // 4w
    w = 0.25 * s;
    x = (R(2, 1) - R(1, 2)) / s;
    y = (R(0, 2) - R(2, 0)) / s;
    z = (R(1, 0) - R(0, 1)) / s;
  } else if (R(0, 0) >= R(1, 1) && R(0, 0) >= R(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + R(0, 0) - R(1, 1) - R(2, 2));  // 4x
    w = (R(2, 1) - R(1, 2)) / s;
    x = 0.25 * s;
    y = (R(0, 1) + R(1, 0)) / s;
    z = (R(0, 2) + R(2, 0)) / s;
  } else if (R(1, 1) >= R(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 - R(0, 0) + R(1, 1) - R(2, 2));  // 4y
    w = (R(0, 2) - R(2, 0)) / s;
    x = (R(0, 1) + R(1, 0)) / s;
    y = 0.25 * s;
    z = (R(1, 2) + R(2, 1)) / s;
  } else {
    const double s = 2.0 * std::sqrt(1.0 - R(0, 0) - R(1, 1) + R(2, 2));  // 4z
    w = (R(1, 0) - R(0, 1)) / s;
    x = (R(0, 2) + R(2, 0)) / s;
    y = (R(1, 2) + R(2, 1)) / s;
    z = 0.25 * s;
  }
  if (w < 0.0) {
    w = -w;
    x = -x;
    y = -y;
    z = -z;
  }  // one hemisphere, for reproducible output
  // Re-normalise: a matrix built from rounded vectors is orthonormal only to ~1e-16.
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  return glm::dquat(w / n, x / n, y / n, z / n);
}

glm::dquat quat_from_axis_angle_deg(const glm::dvec3& axis, double deg) {
  double c, s;
  half_angle(deg, c, s);
  return glm::dquat(c, s * axis.x, s * axis.y, s * axis.z);
}

glm::dquat quat_from_euler_deg(double yaw_deg, double pitch_deg, double roll_deg) {
  const glm::dquat qy = quat_from_axis_angle_deg({0.0, 1.0, 0.0}, yaw_deg);
  const glm::dquat qx = quat_from_axis_angle_deg({1.0, 0.0, 0.0}, pitch_deg);
  const glm::dquat qz = quat_from_axis_angle_deg({0.0, 0.0, 1.0}, roll_deg);
  glm::dquat q = qy * qx * qz;
  if (q.w < 0.0) q = -q;
  return q;
}

LookAt quat_look_at(const glm::dvec3& position, const glm::dvec3& target, const glm::dvec3& up,
                    double roll_deg, double parallel_tolerance) {
  const glm::dvec3 d = target - position;
  const double dlen = glm::length(d);
  if (!(dlen > 0.0)) return {LookAtStatus::TargetAtPosition, {}};
  const double ulen = glm::length(up);
  if (!(ulen > 0.0)) return {LookAtStatus::UpIsZero, {}};
  const glm::dvec3 f = d / dlen;
  const glm::dvec3 c = glm::cross(f, up / ulen);
  const double clen = glm::length(c);
  if (!(clen > parallel_tolerance)) return {LookAtStatus::UpParallel, {}};
  const glm::dvec3 r = c / clen;
  const glm::dvec3 u = glm::cross(r, f);
  const glm::dmat3 basis(r, u, -f);  // columns
  glm::dquat q = quat_from_matrix(basis);
  if (roll_deg != 0.0) {
    q = q * quat_from_axis_angle_deg({0.0, 0.0, 1.0}, roll_deg);
    if (q.w < 0.0) q = -q;
  }
  return {LookAtStatus::Ok, q};
}

}  // namespace pathcast::path
