#include "path/quaternion.h"

#include <cmath>
#include <numbers>

namespace pathcast::path {

glm::dvec3 quat_log(const glm::dquat& q) {
  const glm::dvec3 v(q.x, q.y, q.z);
  const double s = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  if (s == 0.0) return q.w >= 0.0 ? glm::dvec3(0.0) : glm::dvec3(std::numbers::pi, 0.0, 0.0);
  // atan2 stays accurate at both ends (θ near 0 and near π), unlike acos(w).
  const double theta = std::atan2(s, q.w);
  return v * (theta / s);
}

glm::dquat quat_exp(const glm::dvec3& v) {
  const double s2 = v.x * v.x + v.y * v.y + v.z * v.z;
  const double s = std::sqrt(s2);
  if (s < 1e-8) {
    const glm::dvec3 u = v * (1.0 - s2 / 6.0);
    return glm::dquat(1.0 - s2 / 2.0, u.x, u.y, u.z);
  }
  const glm::dvec3 u = v * (std::sin(s) / s);
  return glm::dquat(std::cos(s), u.x, u.y, u.z);
}

glm::dquat quat_slerp(const glm::dquat& a, const glm::dquat& b, double h) {
  return a * quat_exp(h * quat_log(glm::conjugate(a) * b));
}

void canonicalise(std::vector<glm::dquat>& keys) {
  for (std::size_t i = 1; i < keys.size(); ++i)
    if (glm::dot(keys[i], keys[i - 1]) < 0.0) keys[i] = -keys[i];
}

glm::dquat in_hemisphere_of(const glm::dquat& q, const glm::dquat& reference) {
  return glm::dot(q, reference) < 0.0 ? -q : q;
}

bool same_rotation_exactly(const glm::dquat& q, const glm::dquat& r) {
  const bool plus = q.w == r.w && q.x == r.x && q.y == r.y && q.z == r.z;
  const bool minus = q.w == -r.w && q.x == -r.x && q.y == -r.y && q.z == -r.z;
  return plus || minus;
}

double rotation_angle_between(const glm::dquat& q, const glm::dquat& r) {
  const glm::dquat d = in_hemisphere_of(glm::conjugate(q) * r, glm::dquat(1.0, 0.0, 0.0, 0.0));
  return 2.0 * glm::length(quat_log(d));
}

}  // namespace pathcast::path
