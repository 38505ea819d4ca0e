#include "interop/gltf_import_notes.h"

#include <algorithm>
#include <numbers>

#include "base/format.h"
#include "interop/import_checks.h"

namespace pathcast::interop::gltf {

bool any(const std::vector<const Channel*>& cs, Interpolation i) {
  return std::any_of(cs.begin(), cs.end(), [i](const Channel* c) { return c->sampler.interpolation == i; });
}

std::vector<std::string> import_notes(const ImportFacts& f) {
  std::vector<std::string> n;
  n.push_back("Imported by `pathcast import` from " + f.file + " (glTF 2.0).");
  n.push_back("Camera: " + f.cam_label + ", perspective, yfov " + shortest(f.yfov) +
              " rad = " + shortest(f.yfov * 180.0 / std::numbers::pi) + " degrees");
  n.push_back("(aspectRatio is not used: pathcast takes the image size from the scene or the command line).");
  n.push_back("Animation " + std::to_string(f.animation.index) + name_suffix(f.animation.name) +
              ", its channels:");
  for (const Channel& c : f.animation.channels)
    n.push_back("  node " + std::to_string(c.node) + name_suffix(f.nodes[c.node].name) + " " +
                std::string(target_name(c.target)) + " " + std::string(to_string(c.sampler.interpolation)) +
                " (" + std::to_string(c.sampler.keys()) + " keys)");
  for (const std::string& e : f.extra_notes) n.push_back(e + ".");
  if (f.chain.size() > 1) {
    std::string parents;
    for (std::size_t k = 1; k < f.chain.size(); ++k)
      parents += (k > 1 ? " <- " : "") + std::string("node ") + std::to_string(f.chain[k]) +
                 name_suffix(f.nodes[f.chain[k]].name);
    n.push_back("Parents (their transforms are applied): " + parents + ".");
  }
  n.push_back("");
  n.push_back("Source interpolation -> pathcast methods:");
  if (f.spec.orientation == path::OrientationMethod::Slerp)
    n.push_back("  orientation slerp: glTF LINEAR rotations are shortest-arc slerps (STEP ones: held).");
  else
    n.push_back(
        "  orientation squad: the closest to glTF CUBICSPLINE rotations (normalised component-wise "
        "Hermite curves); equal at every key, close between.");
  if (f.exact_handles)
    n.push_back(
        "  position bezier with handles: a glTF CUBICSPLINE translation is a cubic Hermite curve, and "
        "these handles make the same cubic (control points p + Δ·tangent/3).");
  else if (f.spec.position == path::PositionMethod::Bezier)
    n.push_back(
        "  position bezier: the closest to cubic motion that moves through several nodes; equal at keys.");
  else
    n.push_back("  position linear: glTF LINEAR translations are linear in time (STEP ones: held).");
  if (any(f.moves_position, Interpolation::Step) || any(f.moves_rotation, Interpolation::Step))
    n.push_back("  STEP holds each value until the next key: a second key " + shortest(kStepHold) +
                " s before each jump holds it (docs/motion.md#holds).");
  const bool single = f.moves_position.size() <= 1 && f.moves_rotation.size() <= 1;
  n.push_back(single ? "  Between keys the path follows the source exactly except where noted above."
                     : "  Several nodes move the camera: the path equals the source at every key time, not "
                       "necessarily between.");
  n.push_back("");
  n.push_back(
      "Conventions: glTF's camera looks down its local -Z with +Y up, as pathcast's "
      "(docs/motion.md#conventions);");
  n.push_back(f.up == UpAxis::Y
                  ? "the world is +Y up as glTF specifies (--up y); quaternions stored x,y,z,w are written "
                    "as quat_wxyz"
                  : "the source world is Z-up (--up z): rotated -90 degrees about X into pathcast's +Y up; "
                    "quaternions stored x,y,z,w are written as quat_wxyz");
  n.push_back(
      "(signs canonicalised, docs/motion.md#quaternion-basics). Key times are 32-bit floats in glTF: one "
      "within float rounding of a");
  n.push_back("frame time k/" + shortest(f.fps) +
              " is read as that frame time. Rotations come from the world matrix by "
              "polar decomposition.");
  return n;
}

}  // namespace pathcast::interop::gltf
