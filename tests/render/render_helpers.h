// Small scenes and poses shared by the render tests.
#pragma once

#include <cmath>
#include <glm/gtc/quaternion.hpp>

#include "path/camera_path.h"
#include "render/embree_scene.h"
#include "render/film.h"
#include "render/frame_renderer.h"
#include "scene/geometry.h"
#include "scene/primitives.h"

namespace pathcast::render::testing {

inline path::Pose pose_at(const glm::dvec3& position, const glm::dquat& orientation, double fov_deg) {
  path::Pose p;
  p.position = position;
  p.orientation = orientation;
  p.fov_deg = fov_deg;
  return p;
}

// Orientation looking from `eye` toward `target` with +Y up (camera looks down −Z).
inline glm::dquat look_at(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up = {0, 1, 0}) {
  const glm::dvec3 f = glm::normalize(target - eye);
  const glm::dvec3 r = glm::normalize(glm::cross(f, up));
  const glm::dvec3 u = glm::cross(r, f);
  const glm::dmat3 m(r, u, -f);  // columns: camera x, y, z in world
  return glm::normalize(glm::quat_cast(m));
}

inline scene::RenderSettings settings(int w, int h, scene::Integrator integrator, int spp = 1, int ao = 4) {
  scene::RenderSettings s;
  s.width = w;
  s.height = h;
  s.integrator = integrator;
  s.spp = spp;
  s.ao_samples = ao;
  return s;
}

inline scene::TriangleMesh colored(scene::TriangleMesh m, const glm::dvec3& color) {
  m.color = color;
  return m;
}

}  // namespace pathcast::render::testing
