// glTF 2.0 animation samplers evaluated exactly as the specification says
// (§3.11, Appendix C): STEP holds each value until the next key, LINEAR
// interpolates translations and scales linearly and rotations by the
// shortest-arc slerp, CUBICSPLINE is the cubic Hermite spline of the stored
// in-tangents, values and out-tangents (tangents scaled by the key interval),
// rotations normalised afterwards. Before the first key and after the last
// the end values hold.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <string_view>
#include <vector>

namespace pathcast::interop {

enum class Interpolation { Step, Linear, CubicSpline };
std::string_view to_string(Interpolation i);  // "STEP", "LINEAR", "CUBICSPLINE"

// A sampler with `width` components per value (3 for translation/scale, 4
// for a rotation stored x, y, z, w).
struct Sampler {
  Interpolation interpolation = Interpolation::Linear;
  int width = 3;
  std::vector<double> times;   // strictly increasing
  std::vector<double> values;  // width per key; CUBICSPLINE: in-tangent, value, out-tangent per key

  std::size_t keys() const { return times.size(); }
  // Component c of value k (and of its tangents, for CUBICSPLINE).
  double value(std::size_t k, int c) const;
  double in_tangent(std::size_t k, int c) const;
  double out_tangent(std::size_t k, int c) const;
};

glm::dvec3 sample_vec3(const Sampler& s, double t);
glm::dquat sample_rotation(const Sampler& s, double t);  // unit
double sample_scalar(const Sampler& s, double t);        // width 1

// d/dt of a translation sampler at t; at a key the one-sided derivative
// (`right`: of the segment starting there). Zero outside the keys and for STEP.
glm::dvec3 sample_vec3_derivative(const Sampler& s, double t, bool right);

}  // namespace pathcast::interop
