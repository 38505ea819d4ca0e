// Writes small glTF 2.0 assets for the importer tests: nodes, one perspective
// camera, one animation; the buffer as an external .bin, a base64 data URI
// or a .glb BIN chunk. Values are stored as 32-bit floats, as glTF requires.
#pragma once

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "interop/gltf_document.h"

namespace pathcast::testing {

class GltfBuilder {
 public:
  enum class Storage { ExternalBin, DataUri, Glb };

  GltfBuilder() {
    json_["asset"] = {{"version", "2.0"}};
    json_["nodes"] = nlohmann::json::array();
    json_["cameras"] = nlohmann::json::array();
    json_["accessors"] = nlohmann::json::array();
    json_["bufferViews"] = nlohmann::json::array();
    json_["animations"] = nlohmann::json::array(
        {{{"samplers", nlohmann::json::array()}, {"channels", nlohmann::json::array()}}});
  }

  nlohmann::json& json() { return json_; }

  int add_node(nlohmann::json node) {
    json_["nodes"].push_back(std::move(node));
    return static_cast<int>(json_["nodes"].size()) - 1;
  }
  int add_camera(double yfov, const std::string& name = "") {
    nlohmann::json c = {{"type", "perspective"}, {"perspective", {{"yfov", yfov}, {"znear", 0.1}}}};
    if (!name.empty()) c["name"] = name;
    json_["cameras"].push_back(c);
    return static_cast<int>(json_["cameras"].size()) - 1;
  }
  void add_child(int parent, int child) { json_["nodes"][parent]["children"].push_back(child); }

  // An accessor of floats (count = values.size() / width).
  int add_floats(const std::vector<double>& values, const std::string& type, int width, bool minmax = false) {
    const std::size_t offset = bin_.size();
    for (double v : values) {
      const float f = static_cast<float>(v);
      char b[4];
      std::memcpy(b, &f, 4);
      bin_.append(b, 4);
    }
    json_["bufferViews"].push_back(
        {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size() * 4}});
    nlohmann::json a = {{"bufferView", json_["bufferViews"].size() - 1},
                        {"componentType", 5126},
                        {"count", values.size() / width},
                        {"type", type}};
    if (minmax) {
      a["min"] = {static_cast<float>(values.front())};
      a["max"] = {static_cast<float>(values.back())};
    }
    json_["accessors"].push_back(a);
    return static_cast<int>(json_["accessors"].size()) - 1;
  }

  // A channel on `node`'s `path` ("translation", "rotation", "scale").
  // Rotation values are x, y, z, w; CUBICSPLINE values are in-tangent,
  // value, out-tangent per key.
  void animate(int node, const std::string& path, const std::string& interpolation,
               const std::vector<double>& times, const std::vector<double>& values) {
    const int input = add_floats(times, "SCALAR", 1, true);
    const int width = path == "rotation" ? 4 : 3;
    const int output = add_floats(values, width == 4 ? "VEC4" : "VEC3", width);
    auto& anim = json_["animations"][0];
    anim["samplers"].push_back({{"input", input}, {"output", output}, {"interpolation", interpolation}});
    anim["channels"].push_back(
        {{"sampler", anim["samplers"].size() - 1}, {"target", {{"node", node}, {"path", path}}}});
  }

  // Writes the asset as `dir/name.gltf` (or .glb) and returns its path.
  std::string write(const std::filesystem::path& dir, const std::string& name, Storage storage) const {
    std::filesystem::create_directories(dir);
    nlohmann::json j = json_;
    if (j["animations"][0]["channels"].empty()) j.erase("animations");
    std::string bin = bin_;
    if (storage == Storage::ExternalBin) {
      std::ofstream(dir / (name + ".bin"), std::ios::binary) << bin;
      j["buffers"] = {{{"byteLength", bin.size()}, {"uri", name + ".bin"}}};
    } else if (storage == Storage::DataUri) {
      j["buffers"] = {{{"byteLength", bin.size()},
                       {"uri", "data:application/octet-stream;base64," + interop::encode_base64(bin)}}};
    } else {
      j["buffers"] = {{{"byteLength", bin.size()}}};
    }
    const std::filesystem::path file = dir / (name + (storage == Storage::Glb ? ".glb" : ".gltf"));
    std::ofstream out(file, std::ios::binary);
    if (storage != Storage::Glb) {
      out << j.dump(1);
      return file.string();
    }
    std::string text = j.dump();
    while (text.size() % 4) text += ' ';
    while (bin.size() % 4) bin += '\0';
    auto u32 = [&out](std::uint32_t v) {
      for (int i = 0; i < 4; ++i) out.put(static_cast<char>((v >> (8 * i)) & 0xFF));
    };
    u32(0x46546C67);
    u32(2);
    u32(static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + bin.size()));
    u32(static_cast<std::uint32_t>(text.size()));
    u32(0x4E4F534A);
    out << text;
    u32(static_cast<std::uint32_t>(bin.size()));
    u32(0x004E4942);
    out << bin;
    return file.string();
  }

 private:
  nlohmann::json json_;
  std::string bin_;
};

}  // namespace pathcast::testing
