// What the generators know of a scene: the box of its subject — every
// object but the ground planes, whose hundreds of units would otherwise
// decide the framing — and how far a camera must stand to see all of it.
#pragma once

#include <glm/vec3.hpp>

namespace pathcast::generate {

struct SceneBox {
  glm::dvec3 min{0.0}, max{0.0};

  glm::dvec3 centre() const { return 0.5 * (min + max); }
  glm::dvec3 size() const { return max - min; }
  // Half the diagonal: the radius of a sphere around the box.
  double radius() const;
  double ground() const { return min.y; }  // heights are measured from here
  // Corner c of 8: bit 0 picks max.x over min.x, bit 1 max.y, bit 2 max.z.
  glm::dvec3 corner(int c) const {
    return {c & 1 ? max.x : min.x, c & 2 ? max.y : min.y, c & 4 ? max.z : min.z};
  }
};

// The distance from the box's centre at which the sphere around the box
// fills the vertical field of view `fov_deg` (the narrower one of a
// landscape image): radius / sin(fov/2). From there every part of the box
// is in view whatever the direction.
double framing_distance(const SceneBox& box, double fov_deg);

// The smallest distance from the box's centre at which a camera looking at
// the centre from `elevation_deg` above it sees every corner of the box
// inside 90 % of its image (vertical fov `fov_deg`, width/height `aspect`),
// from every azimuth when `all_around` (an orbit), else from the +Z side.
// Tighter than framing_distance, which it never exceeds by more than the
// margin: a flat scene is not framed as if it were a ball.
double framing_distance(const SceneBox& box, double fov_deg, double aspect, double elevation_deg,
                        bool all_around);

}  // namespace pathcast::generate
