// A glTF 2.0 asset as JSON plus its binary buffers, from a .gltf (JSON with
// external or base64 `data:` buffers) or a .glb (JSON and BIN chunks), and
// typed reads of its accessors (glTF 2.0 §3.6). Every problem is an Error
// naming the file and the JSON pointer of the value at fault.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "interop/json_input.h"

namespace pathcast::interop {

class GltfDocument {
 public:
  // Reads `path` (.gltf or .glb, told apart by the GLB magic, not the name).
  // External buffers are resolved relative to the file; a missing one is
  // Error(NoInput) naming it.
  static GltfDocument load(const std::string& path);

  const std::string& file() const { return file_; }
  JsonRef root() const { return JsonRef(json_, file_); }

  // Accessor `index` (referred to from `from`) read as `count × components`
  // doubles. Float components always; with `normalized_ok`, also the
  // normalized integer types glTF allows for rotations (§3.11: signed values
  // map to max(c / (2^(n−1) − 1), −1)). `type` is "SCALAR", "VEC3" or "VEC4".
  std::vector<double> read_accessor(const JsonRef& from, const std::string& type, bool normalized_ok) const;

 private:
  GltfDocument(std::string file, nlohmann::json json, std::vector<std::string> buffers)
      : file_(std::move(file)), json_(std::move(json)), buffers_(std::move(buffers)) {}

  std::string file_;
  nlohmann::json json_;
  std::vector<std::string> buffers_;  // bytes of buffers[i]
};

// Decodes standard base64 (RFC 4648, '=' padding optional); false on a
// character outside the alphabet.
bool decode_base64(std::string_view text, std::string& out);

// Standard base64 with padding.
std::string encode_base64(std::string_view bytes);

}  // namespace pathcast::interop
