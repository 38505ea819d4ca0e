#include "interop/gltf_channels.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>

#include "base/enum_names.h"
#include "base/format.h"
#include "interop/gltf_import.h"
#include "interop/import_checks.h"

namespace pathcast::interop::gltf {

namespace {

// In the order of the enum (base/enum_names.h).
constexpr std::string_view kTargetNames[] = {"translation", "rotation", "scale",
                                             "yfov (KHR_animation_pointer)"};

Sampler read_sampler(const GltfDocument& doc, const JsonRef& s, Target target) {
  Sampler out;
  out.width = target == Target::Rotation ? 4 : target == Target::Yfov ? 1 : 3;
  if (auto i = s.find("interpolation")) {
    const std::string name = i->string();
    if (name == "STEP")
      out.interpolation = Interpolation::Step;
    else if (name == "LINEAR")
      out.interpolation = Interpolation::Linear;
    else if (name == "CUBICSPLINE")
      out.interpolation = Interpolation::CubicSpline;
    else
      i->fail_expected("\"STEP\", \"LINEAR\" or \"CUBICSPLINE\"");
  }
  const JsonRef input = s.get("input");
  out.times = doc.read_accessor(input, "SCALAR", false);
  for (std::size_t k = 1; k < out.times.size(); ++k)
    if (!(out.times[k] > out.times[k - 1]))
      input.fail("key times must increase strictly: time " + std::to_string(k) + " is " +
                 shortest(out.times[k]) + ", after " + shortest(out.times[k - 1]));
  for (double t : out.times)
    if (!(std::abs(t) <= kMaxTime)) input.fail("a key time beyond " + shortest(kMaxTime) + " s");
  const JsonRef output = s.get("output");
  out.values = doc.read_accessor(output,
                                 target == Target::Rotation ? "VEC4"
                                 : target == Target::Yfov   ? "SCALAR"
                                                            : "VEC3",
                                 target == Target::Rotation);
  const std::size_t per_key = out.interpolation == Interpolation::CubicSpline ? 3 : 1;
  if (out.values.size() != out.times.size() * per_key * out.width)
    output.fail("holds " + std::to_string(out.values.size() / out.width) + " values for " +
                std::to_string(out.times.size()) + " key times: expected " +
                std::to_string(out.times.size() * per_key) +
                (per_key == 3 ? " (in-tangent, value, out-tangent per key for CUBICSPLINE)" : ""));
  if (out.interpolation == Interpolation::CubicSpline && out.times.size() < 2)
    input.fail("CUBICSPLINE needs at least 2 keys");
  if (target == Target::Rotation)
    for (std::size_t k = 0; k < out.keys(); ++k) {
      double n = 0.0;
      for (int c = 0; c < 4; ++c) n += out.value(k, c) * out.value(k, c);
      if (!(n > 1e-12)) output.fail("rotation " + std::to_string(k) + " is the zero quaternion");
    }
  return out;
}

}  // namespace

std::string_view target_name(Target t) { return name_of(kTargetNames, t, ""); }

std::optional<Animation> read_animation(const GltfDocument& doc, const std::vector<Node>& nodes,
                                        const std::set<std::size_t>& chain, std::size_t cam_node,
                                        std::vector<std::string>& notes) {
  const std::string yfov_pointer =
      "/cameras/" + std::to_string(*nodes[cam_node].camera) + "/perspective/yfov";
  const auto list = doc.root().find("animations");
  if (!list) return std::nullopt;
  std::optional<Animation> chosen;
  const auto animations = list->items();
  for (std::size_t a = 0; a < animations.size(); ++a) {
    const JsonRef& anim = animations[a];
    const JsonRef samplers = anim.get("samplers");
    Animation out;
    out.index = a;
    if (auto n = anim.find("name")) out.name = n->string();
    for (const JsonRef& ch : anim.get("channels").items()) {
      const JsonRef target = ch.get("target");
      // KHR_animation_pointer: the chosen camera's yfov may be animated.
      if (target.has("path") && target.get("path").json() == "pointer") {
        const auto ext = target.find("extensions");
        if (!ext || !ext->has("KHR_animation_pointer")) continue;
        if (ext->get("KHR_animation_pointer").get("pointer").string() != yfov_pointer) continue;
        const JsonRef sampler = samplers.at(ch.get("sampler").index(samplers.size(), "samplers"));
        Sampler fov = read_sampler(doc, sampler, Target::Yfov);
        for (std::size_t k = 0; k < fov.keys(); ++k)
          if (!(fov.value(k, 0) > 0.0 && fov.value(k, 0) < std::numbers::pi))
            sampler.get("output").fail("yfov " + std::to_string(k) + " is " + shortest(fov.value(k, 0)) +
                                       ": expected radians, 0 < yfov < π");
        out.channels.push_back({cam_node, Target::Yfov, std::move(fov)});
        continue;
      }
      const auto node_ref = target.find("node");
      if (!node_ref) continue;  // glTF: a channel without a node is for an extension; ignore it
      const std::size_t node = node_ref->index(nodes.size(), "nodes");
      const std::string path = target.get("path").string();
      Target t;
      if (path == "translation")
        t = Target::Translation;
      else if (path == "rotation")
        t = Target::Rotation;
      else if (path == "scale")
        t = Target::Scale;
      else if (path == "weights")
        continue;  // morph targets do not move a camera
      else
        target.get("path").fail_expected("\"translation\", \"rotation\", \"scale\" or \"weights\"");
      const JsonRef sampler = samplers.at(ch.get("sampler").index(samplers.size(), "samplers"));
      if (!chain.count(node)) continue;
      if (nodes[node].matrix)
        node_ref->fail(
            "targets node " + std::to_string(node) +
            ", which has a 'matrix': glTF animates only nodes given by translation/rotation/scale");
      out.channels.push_back({node, t, read_sampler(doc, sampler, t)});
    }
    if (out.channels.empty()) continue;
    if (!chosen)
      chosen = std::move(out);
    else
      notes.push_back("animation " + std::to_string(a) + name_suffix(out.name) +
                      " also moves this camera; only animation " + std::to_string(chosen->index) +
                      " is imported");
  }
  return chosen;
}

glm::dmat4 local_matrix(const Node& node, std::size_t index, const std::vector<Channel>& channels, double t) {
  if (node.matrix) return *node.matrix;
  glm::dvec3 tr = node.translation, sc = node.scale;
  glm::dquat rot = node.rotation;
  for (const Channel& c : channels) {
    if (c.node != index || c.target == Target::Yfov) continue;
    if (c.target == Target::Translation)
      tr = sample_vec3(c.sampler, t);
    else if (c.target == Target::Scale)
      sc = sample_vec3(c.sampler, t);
    else
      rot = sample_rotation(c.sampler, t);
  }
  return glm::translate(glm::dmat4(1.0), tr) * glm::dmat4(glm::mat3_cast(rot)) *
         glm::scale(glm::dmat4(1.0), sc);
}

std::vector<double> key_times(const std::vector<Channel>& channels, double fps) {
  std::set<double> base;
  for (const Channel& c : channels)
    for (double t : c.sampler.times) base.insert(snap_to_frame(t, fps));
  std::set<double> out = base;
  for (const Channel& c : channels) {
    if (c.sampler.interpolation != Interpolation::Step) continue;
    for (std::size_t k = 1; k < c.sampler.keys(); ++k) {
      const double t = snap_to_frame(c.sampler.times[k], fps);
      auto it = base.find(t);
      const double before = *std::prev(it);
      out.insert(t - std::min(kStepHold, (t - before) / 2));
    }
  }
  return {out.begin(), out.end()};
}

}  // namespace pathcast::interop::gltf
