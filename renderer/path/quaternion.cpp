#include "path/quaternion.h"

#include <cmath>

namespace pathcast::path {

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
