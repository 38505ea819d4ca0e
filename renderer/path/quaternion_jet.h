// Quaternion log/exp on jets (see jet.h): the formulas of quaternion.h,
// differentiated exactly. Used for the angular velocity, acceleration and
// jerk of a segment (CameraPath::motion_at), never for poses.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "path/jet.h"

namespace pathcast::path {

struct JetVec3 {
  Jet x, y, z;
};

struct JetQuat {
  Jet w, x, y, z;
};

JetVec3 operator*(const Jet& s, const glm::dvec3& v);
JetVec3 operator*(const Jet& s, const JetVec3& v);
JetQuat operator*(const JetQuat& a, const JetQuat& b);
JetQuat operator*(const glm::dquat& a, const JetQuat& b);
JetQuat conjugate(const JetQuat& q);

// exp and log as in quaternion.h, analytic through zero angle: exp uses
// cos√x and sin√x/√x of x = |v|², log uses atan(√y)/√y of y = |v|²/w² near
// the identity, so a jet whose value is the identity is differentiated
// correctly (where |v| itself is not differentiable). At q = −1 exactly, log
// is π·antipodal_axis held still, as quat_log's value (the limit for a q that
// moves through −1 in a plane containing that axis).
JetQuat jet_exp(const JetVec3& v);
JetVec3 jet_log(const JetQuat& q, const glm::dvec3& antipodal_axis = {1.0, 0.0, 0.0});

// World-frame ω = 2 q' q̄ with its first two time derivatives, from the jet of q(t).
struct AngularMotion {
  glm::dvec3 omega{0.0}, alpha{0.0}, jerk{0.0};
};
AngularMotion angular_motion(const JetQuat& q);

}  // namespace pathcast::path
