#include "scene/material.h"

#include <assimp/material.h>
#include <assimp/scene.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <glm/common.hpp>
#include <optional>
#include <span>

#include "base/error.h"
#include "scene/scene.h"

namespace pathcast::scene {

namespace {

// A name from a mesh file as shown in a message: printable ASCII, other
// bytes as \xNN (a newline must not break the one-line error).
std::string printable(const std::string& s) {
  std::string out;
  for (const char ch : s.substr(0, 300)) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7f) {
      out += ch;
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    }
  }
  return s.size() > 300 ? out + "..." : out;
}

std::optional<glm::dvec3> finite_rgb(const aiColor4D& c) {
  const glm::dvec3 rgb(c.r, c.g, c.b);
  if (!std::isfinite(rgb.x) || !std::isfinite(rgb.y) || !std::isfinite(rgb.z)) return std::nullopt;
  return glm::max(rgb, glm::dvec3(0.0));
}

struct Context {
  const aiScene& scene;
  const aiMaterial& material;
  const std::string& mesh_path;
  std::string what;  // "material 'name'" for messages

  [[noreturn]] void fail(ExitCode code, const std::string& message) const {
    throw Error(code, SourceMark{mesh_path, 0, 0}, what + ": " + message);
  }

  // The texture file a material names, resolved against the mesh file's
  // directory; it must be a readable regular file (else exit 66).
  std::string resolve(const std::string& written) const {
    const std::filesystem::path base = std::filesystem::path(mesh_path).parent_path();
    std::filesystem::path p(written);
    if (p.is_relative()) p = base / p;
    std::error_code ec;
    // Files written on Windows often separate with backslashes.
    if (!std::filesystem::exists(p, ec) && written.find('\\') != std::string::npos) {
      std::string slashed = written;
      for (char& c : slashed)
        if (c == '\\') c = '/';
      std::filesystem::path q(slashed);
      if (q.is_relative()) q = base / q;
      if (std::filesystem::exists(q, ec)) p = q;
    }
    const std::string resolved = p.lexically_normal().string();
    const std::string named = "'" + printable(written) + "' (" + printable(resolved) + ")";
    const auto status = std::filesystem::status(p, ec);
    std::string problem;
    if (!std::filesystem::exists(status))
      problem = "base-colour texture not found: " + named + "; texture paths are relative to the mesh file";
    else if (!std::filesystem::is_regular_file(status))
      problem = "base-colour texture is not a regular file: " + named;
    else if (::access(p.c_str(), R_OK) != 0)
      problem = "base-colour texture not readable: " + named;
    if (!problem.empty()) fail(ExitCode::NoInput, problem);
    return resolved;
  }

  std::shared_ptr<const TextureImage> embedded(const aiTexture& t, const std::string& written) const {
    const std::string name = mesh_path + "[" + written + "]";
    if (t.mHeight == 0) {  // compressed (PNG, JPEG, ...): mWidth bytes
      const std::span<const unsigned char> bytes(reinterpret_cast<const unsigned char*>(t.pcData), t.mWidth);
      return load_texture_bytes(name, bytes, t.achFormatHint);
    }
    return texture_from_texels(name, static_cast<int>(t.mWidth), static_cast<int>(t.mHeight),
                               reinterpret_cast<const unsigned char*>(t.pcData), "bgra");
  }

  std::shared_ptr<const TextureImage> texture(aiTextureType type) const {
    aiString file;
    if (material.GetTexture(type, 0, &file) != AI_SUCCESS) return nullptr;
    const std::string written = file.C_Str();
    if (written.empty()) return nullptr;
    try {
      if (const aiTexture* t = scene.GetEmbeddedTexture(file.C_Str())) return embedded(*t, written);
      if (written[0] == '*')
        fail(ExitCode::DataError, "base-colour texture '" + printable(written) +
                                      "' names an embedded image "
                                      "that the file does not contain");
      const std::string resolved = resolve(written);
      return load_texture_file(resolved);
    } catch (const Error& e) {
      if (!to_string(e.where()).empty()) throw;  // already placed (missing file)
      fail(e.code(), "base-colour texture '" + printable(written) + "': " + e.message());
    }
  }
};

}  // namespace

MaterialLook material_look(const aiScene& scene, unsigned index, const std::string& mesh_path,
                           bool textures) {
  MaterialLook look{kDefaultColor, nullptr};
  if (index >= scene.mNumMaterials) return look;
  const aiMaterial& material = *scene.mMaterials[index];
  aiString name;
  const bool named = material.Get(AI_MATKEY_NAME, name) == AI_SUCCESS;
  if (named && std::string(name.C_Str()) == AI_DEFAULT_MATERIAL_NAME) return look;
  const Context context{scene, material, mesh_path,
                        "material " + (named ? "'" + printable(name.C_Str()) + "'" : std::to_string(index))};
  aiColor4D c;
  // glTF keeps its colour as the PBR base colour; the other formats as diffuse.
  const bool pbr = material.Get(AI_MATKEY_BASE_COLOR, c) == AI_SUCCESS;
  if (pbr || material.Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS)
    if (const auto rgb = finite_rgb(c)) look.color = *rgb;
  if (!textures) return look;
  if (material.GetTextureCount(aiTextureType_BASE_COLOR) > 0)
    look.texture = context.texture(aiTextureType_BASE_COLOR);
  else if (material.GetTextureCount(aiTextureType_DIFFUSE) > 0)
    look.texture = context.texture(aiTextureType_DIFFUSE);
  if (look.texture && !pbr) look.color = glm::dvec3(1.0);  // map_Kd replaces Kd
  return look;
}

}  // namespace pathcast::scene
