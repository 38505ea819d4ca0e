#include "interop/gltf_animation.h"

#include <algorithm>
#include <cmath>

#include "base/enum_names.h"
#include "path/quaternion.h"

namespace pathcast::interop {

namespace {
// In the order of the enum (base/enum_names.h).
constexpr std::string_view kInterpolationNames[] = {"STEP", "LINEAR", "CUBICSPLINE"};
}  // namespace

std::string_view to_string(Interpolation i) { return name_of(kInterpolationNames, i, "LINEAR"); }

double Sampler::value(std::size_t k, int c) const {
  const std::size_t stride = interpolation == Interpolation::CubicSpline ? 3 : 1;
  const std::size_t slot = interpolation == Interpolation::CubicSpline ? 1 : 0;
  return values[(k * stride + slot) * width + c];
}
double Sampler::in_tangent(std::size_t k, int c) const { return values[(k * 3 + 0) * width + c]; }
double Sampler::out_tangent(std::size_t k, int c) const { return values[(k * 3 + 2) * width + c]; }

namespace {

// The segment [times[i], times[i+1]] holding t and h ∈ [0, 1]; `right`
// decides which segment a key time belongs to. -1: before, keys(): after.
struct Where {
  std::ptrdiff_t segment;
  double h;
};

Where locate(const Sampler& s, double t, bool right = true) {
  const auto& ts = s.times;
  if (ts.size() < 2 || t < ts.front() || (t == ts.front() && !right)) return {-1, 0.0};
  if (t > ts.back() || (t == ts.back() && right)) return {static_cast<std::ptrdiff_t>(ts.size()), 0.0};
  auto it = right ? std::upper_bound(ts.begin(), ts.end(), t) : std::lower_bound(ts.begin(), ts.end(), t);
  const std::ptrdiff_t i = (it - ts.begin()) - 1;
  const double d = ts[i + 1] - ts[i];
  return {i, (t - ts[i]) / d};
}

// Component c of the sampler at t (before normalisation, for rotations).
double component(const Sampler& s, const Where& w, int c) {
  if (w.segment < 0) return s.value(0, c);
  if (w.segment >= static_cast<std::ptrdiff_t>(s.keys()) - 1) return s.value(s.keys() - 1, c);
  const std::size_t i = static_cast<std::size_t>(w.segment);
  const double h = w.h;
  switch (s.interpolation) {
    case Interpolation::Step:
      return s.value(i, c);
    case Interpolation::Linear:
      return (1.0 - h) * s.value(i, c) + h * s.value(i + 1, c);
    case Interpolation::CubicSpline: {
      const double d = s.times[i + 1] - s.times[i];
      const double h2 = h * h, h3 = h2 * h;
      return (2 * h3 - 3 * h2 + 1) * s.value(i, c) + (h3 - 2 * h2 + h) * d * s.out_tangent(i, c) +
             (-2 * h3 + 3 * h2) * s.value(i + 1, c) + (h3 - h2) * d * s.in_tangent(i + 1, c);
    }
  }
  return 0.0;
}

glm::dquat rotation_value(const Sampler& s, std::size_t k) {
  return glm::dquat(s.value(k, 3), s.value(k, 0), s.value(k, 1), s.value(k, 2));
}

glm::dquat normalised(const glm::dquat& q) {
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return n > 0.0 ? glm::dquat(q.w / n, q.x / n, q.y / n, q.z / n) : glm::dquat(1.0, 0.0, 0.0, 0.0);
}

// Shortest-arc slerp of glTF's Appendix C (its reference code switches to
// nlerp for close keys; the exact slerp of path/ is stable there too).
glm::dquat slerp_shortest(const glm::dquat& a, glm::dquat b, double h) {
  if (a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z < 0.0) b = -b;
  return path::quat_slerp(a, b, h);
}

}  // namespace

glm::dvec3 sample_vec3(const Sampler& s, double t) {
  const Where w = locate(s, t);
  return {component(s, w, 0), component(s, w, 1), component(s, w, 2)};
}

double sample_scalar(const Sampler& s, double t) { return component(s, locate(s, t), 0); }

glm::dquat sample_rotation(const Sampler& s, double t) {
  const Where w = locate(s, t);
  if (s.interpolation == Interpolation::Linear && w.segment >= 0 &&
      w.segment < static_cast<std::ptrdiff_t>(s.keys()) - 1) {
    const std::size_t i = static_cast<std::size_t>(w.segment);
    return slerp_shortest(normalised(rotation_value(s, i)), normalised(rotation_value(s, i + 1)), w.h);
  }
  return normalised(
      glm::dquat(component(s, w, 3), component(s, w, 0), component(s, w, 1), component(s, w, 2)));
}

glm::dvec3 sample_vec3_derivative(const Sampler& s, double t, bool right) {
  const Where w = locate(s, t, right);
  if (w.segment < 0 || w.segment >= static_cast<std::ptrdiff_t>(s.keys()) - 1) return glm::dvec3(0.0);
  const std::size_t i = static_cast<std::size_t>(w.segment);
  const double d = s.times[i + 1] - s.times[i], h = w.h;
  glm::dvec3 out(0.0);
  for (int c = 0; c < 3; ++c) {
    switch (s.interpolation) {
      case Interpolation::Step:
        out[c] = 0.0;
        break;
      case Interpolation::Linear:
        out[c] = (s.value(i + 1, c) - s.value(i, c)) / d;
        break;
      case Interpolation::CubicSpline: {
        const double h2 = h * h;
        out[c] = ((6 * h2 - 6 * h) * s.value(i, c) + (-6 * h2 + 6 * h) * s.value(i + 1, c)) / d +
                 (3 * h2 - 4 * h + 1) * s.out_tangent(i, c) + (3 * h2 - 2 * h) * s.in_tangent(i + 1, c);
        break;
      }
    }
  }
  return out;
}

}  // namespace pathcast::interop
