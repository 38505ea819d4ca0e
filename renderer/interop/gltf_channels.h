// glTF import, the animation (gltf_import.cpp): the channels that move the
// chosen camera node or its parents, read and checked, and the node
// transforms they give at a time.
#pragma once

#include <cstddef>
#include <glm/mat4x4.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "interop/gltf_animation.h"
#include "interop/gltf_document.h"
#include "interop/gltf_nodes.h"

namespace pathcast::interop::gltf {

// Yfov: KHR_animation_pointer on /cameras/N/perspective/yfov of the chosen camera.
enum class Target { Translation, Rotation, Scale, Yfov };
std::string_view target_name(Target t);

struct Channel {
  std::size_t node;
  Target target;
  Sampler sampler;
};

struct Animation {
  std::size_t index = 0;
  std::string name;
  std::vector<Channel> channels;  // those that move the chain
};

// The first animation with a channel on the camera or one of its ancestors.
std::optional<Animation> read_animation(const GltfDocument& doc, const std::vector<Node>& nodes,
                                        const std::set<std::size_t>& chain, std::size_t cam_node,
                                        std::vector<std::string>& notes);

// The node's local transform at time t, its animated parts sampled.
glm::dmat4 local_matrix(const Node& node, std::size_t index, const std::vector<Channel>& channels, double t);

// Key times: every channel's key times (snapped to frames), and for STEP
// channels a hold key just before each jump.
std::vector<double> key_times(const std::vector<Channel>& channels, double fps);

}  // namespace pathcast::interop::gltf
