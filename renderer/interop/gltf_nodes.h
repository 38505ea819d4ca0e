// glTF import, the node tree (gltf_import.cpp): the nodes with their
// transforms and parents, and the camera node a `--camera` chooses.
#pragma once

#include <cstddef>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

#include "interop/gltf_document.h"

namespace pathcast::interop::gltf {

struct Node {
  std::string name;
  glm::dvec3 translation{0.0};
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
  glm::dvec3 scale{1.0};
  std::optional<glm::dmat4> matrix;
  std::optional<std::size_t> parent;
  std::optional<std::size_t> camera;
};

// " 'NAME'", or nothing for an unnamed node, animation or camera.
std::string name_suffix(const std::string& name);

// Every node of the file, with its parent. Error 65 for a malformed one.
std::vector<Node> read_nodes(const JsonRef& root);

// The name of the camera a camera node holds ("" when unnamed).
std::string camera_name(const JsonRef& root, const Node& node);

// The camera node `wanted` names (docs/cli.md#import), the first without
// one. Error 65 without a camera, 64 for a name or index that is not one.
std::size_t choose_camera(const JsonRef& root, const std::vector<Node>& nodes, const std::string& wanted);

// The chain from the camera node up to its root (the camera first); a cycle has no root.
std::vector<std::size_t> parent_chain(const GltfDocument& doc, const std::vector<Node>& nodes,
                                      std::size_t cam_node);

}  // namespace pathcast::interop::gltf
