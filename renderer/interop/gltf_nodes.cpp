#include "interop/gltf_nodes.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "base/error.h"
#include "base/format.h"

namespace pathcast::interop::gltf {

namespace {

// The camera nodes in node order, as `--camera INDEX` counts them.
std::vector<std::size_t> camera_nodes(const std::vector<Node>& nodes) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].camera) out.push_back(i);
  return out;
}

}  // namespace

std::string name_suffix(const std::string& name) { return name.empty() ? std::string() : " '" + name + "'"; }

std::vector<Node> read_nodes(const JsonRef& root) {
  std::vector<Node> nodes;
  const auto list = root.find("nodes");
  if (!list) return nodes;
  const auto items = list->items();
  nodes.resize(items.size());
  const std::size_t cameras = root.find("cameras") ? root.get("cameras").size() : 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const JsonRef& n = items[i];
    Node& node = nodes[i];
    if (auto name = n.find("name")) node.name = name->string();
    if (auto m = n.find("matrix")) {
      const auto v = m->numbers(16);
      glm::dmat4 mat;
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) mat[c][r] = v[c * 4 + r];  // column-major, as glm
      node.matrix = mat;
    }
    if (auto t = n.find("translation")) {
      const auto v = t->numbers(3);
      node.translation = {v[0], v[1], v[2]};
    }
    if (auto r = n.find("rotation")) {
      const auto v = r->numbers(4);
      const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
      if (!(len > 1e-6))
        r->fail("expected a unit quaternion [x, y, z, w], found one of length " + shortest(len));
      node.rotation = glm::dquat(v[3] / len, v[0] / len, v[1] / len, v[2] / len);
    }
    if (auto s = n.find("scale")) {
      const auto v = s->numbers(3);
      node.scale = {v[0], v[1], v[2]};
    }
    if (auto c = n.find("camera")) node.camera = c->index(cameras, "cameras");
  }
  for (std::size_t i = 0; i < items.size(); ++i) {
    const auto children = items[i].find("children");
    if (!children) continue;
    for (const JsonRef& c : children->items()) {
      const std::size_t child = c.index(nodes.size(), "nodes");
      if (child == i) c.fail("a node cannot be its own child");
      if (nodes[child].parent)
        c.fail("node " + std::to_string(child) + " is already a child of node " +
               std::to_string(*nodes[child].parent) + " (glTF nodes form trees: one parent each)");
      nodes[child].parent = i;
    }
  }
  return nodes;
}

std::string camera_name(const JsonRef& root, const Node& node) {
  const JsonRef cam = root.get("cameras").at(*node.camera);
  return cam.find("name") ? cam.get("name").string() : std::string();
}

std::size_t choose_camera(const JsonRef& root, const std::vector<Node>& nodes, const std::string& wanted) {
  const auto cams = camera_nodes(nodes);
  if (cams.empty())
    throw Error(ExitCode::DataError, SourceMark{root.file(), 0, 0},
                "no camera: expected a node with a 'camera' (glTF places cameras with nodes)");
  if (wanted.empty()) return cams.front();
  std::string list;
  for (std::size_t k = 0; k < cams.size(); ++k) {
    const Node& n = nodes[cams[k]];
    list +=
        (k ? ", " : "") + std::to_string(k) + " (node " + std::to_string(cams[k]) + name_suffix(n.name) + ")";
  }
  if (std::all_of(wanted.begin(), wanted.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    const std::size_t k = wanted.size() > 9 ? cams.size() : std::stoul(wanted);
    if (k < cams.size()) return cams[k];
    throw Error(ExitCode::Usage, SourceMark{root.file(), 0, 0},
                "--camera " + wanted + ": there are " + std::to_string(cams.size()) + " cameras: " + list);
  }
  for (std::size_t c : cams)
    if (nodes[c].name == wanted) return c;
  for (std::size_t c : cams)
    if (camera_name(root, nodes[c]) == wanted) return c;
  throw Error(ExitCode::Usage, SourceMark{root.file(), 0, 0},
              "--camera '" + wanted + "': no camera node or camera has this name; the cameras are " + list);
}

std::vector<std::size_t> parent_chain(const GltfDocument& doc, const std::vector<Node>& nodes,
                                      std::size_t cam_node) {
  std::vector<std::size_t> chain{cam_node};
  std::set<std::size_t> on_chain{cam_node};
  while (nodes[chain.back()].parent) {
    const std::size_t p = *nodes[chain.back()].parent;
    if (!on_chain.insert(p).second)
      throw Error(ExitCode::DataError, SourceMark{doc.file(), 0, 0},
                  "/nodes/" + std::to_string(p) + "/children: the node hierarchy has a cycle");
    chain.push_back(p);
  }
  return chain;
}

}  // namespace pathcast::interop::gltf
