#include "interop/gltf_import.h"

#include <cmath>
#include <numbers>
#include <set>

#include "base/error.h"
#include "base/format.h"
#include "interop/gltf_channels.h"
#include "interop/gltf_import_notes.h"
#include "interop/gltf_nodes.h"
#include "interop/import_checks.h"
#include "path/rotation_forms.h"

namespace pathcast::interop {

using namespace gltf;

double snap_to_frame(double t, double fps) {
  const double k = std::round(t * fps);
  if (std::abs(k) > 1e12) return t;
  const double frame = k / fps;
  return static_cast<float>(frame) == static_cast<float>(t) ? frame : t;
}

ImportedPath import_gltf(const GltfDocument& doc, const ImportOptions& options) {
  const JsonRef root = doc.root();
  const std::vector<Node> nodes = read_nodes(root);
  const std::size_t cam_node = choose_camera(root, nodes, options.camera);
  const JsonRef camera = root.get("cameras").at(*nodes[cam_node].camera);
  const std::string type = camera.get("type").string();
  if (type != "perspective")
    camera.get("type").fail("expected \"perspective\" (pathcast renders a pinhole camera), found " +
                            describe(camera.get("type").json()));
  const JsonRef yfov_ref = camera.get("perspective").get("yfov");
  const double yfov = yfov_ref.number([](double v) { return v > 0.0 && v < std::numbers::pi; },
                                      "a vertical field of view in radians, 0 < yfov < π");

  const std::vector<std::size_t> chain = parent_chain(doc, nodes, cam_node);
  const std::set<std::size_t> on_chain(chain.begin(), chain.end());

  ImportedPath out;
  std::vector<std::string> extra_notes;
  const auto animation = read_animation(doc, nodes, on_chain, cam_node, extra_notes);
  const std::string cam_label = "node " + std::to_string(cam_node) + name_suffix(nodes[cam_node].name) +
                                ", camera " + std::to_string(*nodes[cam_node].camera) +
                                name_suffix(camera_name(root, nodes[cam_node]));
  if (!animation)
    throw Error(ExitCode::DataError, SourceMark{doc.file(), 0, 0},
                "camera " + cam_label +
                    " is not animated: no animation channel moves it or its parents "
                    "(a camera path needs at least 2 keys)");
  const std::vector<Channel>& channels = animation->channels;

  // fps: the option, else what pathcast wrote when it exported the file, else 30.
  double fps = 30.0;
  if (auto extras = root.get("asset").find("extras"))
    if (extras->is_object() && extras->has("pathcast_fps"))
      fps = extras->get("pathcast_fps").number([](double v) { return v > 0.0 && v <= 1e4; }, "an fps > 0");
  if (options.fps) fps = *options.fps;

  const std::vector<double> times = key_times(channels, fps);
  if (times.size() < 2)
    throw Error(
        ExitCode::DataError, SourceMark{doc.file(), 0, 0},
        "the animation of camera " + cam_label + " has a single key time: a camera path needs at least 2");

  // Which channels move the position (the camera's translation, anything on
  // an ancestor) and which the orientation (rotations, ancestors' scales).
  std::vector<const Channel*> moves_position, moves_rotation;
  for (const Channel& c : channels) {
    const bool own = c.node == cam_node;
    if ((own && c.target == Target::Translation) || !own) moves_position.push_back(&c);
    if (c.target == Target::Rotation || (!own && c.target == Target::Scale)) moves_rotation.push_back(&c);
  }
  const bool exact_handles = moves_position.size() == 1 && moves_position[0]->node == cam_node &&
                             moves_position[0]->sampler.interpolation == Interpolation::CubicSpline;

  path::PathSpec& spec = out.spec;
  spec.fps = fps;
  spec.position = exact_handles || any(moves_position, Interpolation::CubicSpline)
                      ? path::PositionMethod::Bezier
                      : path::PositionMethod::Linear;
  spec.orientation = any(moves_rotation, Interpolation::CubicSpline) ? path::OrientationMethod::Squad
                                                                     : path::OrientationMethod::Slerp;
  const glm::dquat to_world = world_from_source(options.up);
  const glm::dmat3 to_world_m = glm::mat3_cast(to_world);

  // The parents' transform (static when exact_handles) maps the camera's
  // local translation, and its Hermite tangents, into the world.
  auto parent_matrix = [&](double t) {
    glm::dmat4 m(1.0);
    for (std::size_t k = chain.size(); k-- > 1;) m = m * local_matrix(nodes[chain[k]], chain[k], channels, t);
    return m;
  };

  std::vector<glm::dquat> qs;
  for (double t : times) {
    const glm::dmat4 world = parent_matrix(t) * local_matrix(nodes[cam_node], cam_node, channels, t);
    const auto rot = closest_rotation(glm::dmat3(world));
    if (!rot)
      throw Error(
          ExitCode::DataError, SourceMark{doc.file(), 0, 0},
          "camera " + cam_label + " at t = " + shortest(t) +
              " s: its world transform is singular or mirrored (a zero or negative scale on the way)");
    path::Keyframe key;
    key.t = t;
    key.position = to_world_m * glm::dvec3(world[3]);
    qs.push_back(to_world * path::quat_from_matrix(*rot));
    key.fov_deg = yfov * 180.0 / std::numbers::pi;
    for (const Channel& c : channels)
      if (c.target == Target::Yfov) key.fov_deg = sample_scalar(c.sampler, t) * 180.0 / std::numbers::pi;
    spec.keys.push_back(key);
  }
  canonicalise_signs(qs);
  for (std::size_t i = 0; i < qs.size(); ++i) spec.keys[i].orientation = qs[i];

  if (exact_handles) {
    const Sampler& s = moves_position[0]->sampler;
    const glm::dmat3 linear = to_world_m * glm::dmat3(parent_matrix(times[0]));
    for (std::size_t i = 0; i + 1 < times.size(); ++i) {
      const double d = times[i + 1] - times[i];
      spec.keys[i].handles.out =
          spec.keys[i].position + d / 3.0 * (linear * sample_vec3_derivative(s, times[i], true));
      spec.keys[i + 1].handles.in =
          spec.keys[i + 1].position - d / 3.0 * (linear * sample_vec3_derivative(s, times[i + 1], false));
    }
    out.handles = true;
  }
  check_importable(spec, doc.file());

  // The file explains itself.
  out.notes = import_notes({doc.file(), cam_label, yfov, *animation, nodes, extra_notes, chain, spec,
                            exact_handles, moves_position, moves_rotation, options.up, fps});
  return out;
}

}  // namespace pathcast::interop
