// Textured test files written by the tests themselves: a 4×4 PNG of
// distinct sRGB colours, an OBJ+MTL quad and glTF quads (external image,
// embedded data URI) that show it upright, and the linear colours expected.
// Shared by the scene, render and CLI tests.
#pragma once

#include <OpenImageIO/imageio.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace pathcast::testing::textures {

constexpr int kSide = 4;

// Texel (i, j), column i from the left, row j from the top: every texel has
// its own colour, so any flip or offset changes what a pixel shows.
inline std::array<unsigned char, 3> srgb_texel(int i, int j) {
  return {static_cast<unsigned char>(30 + 60 * i), static_cast<unsigned char>(30 + 60 * j),
          static_cast<unsigned char>(15 * (4 * j + i))};
}

inline double srgb_to_linear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

inline std::array<double, 3> linear_texel(int i, int j) {
  const auto t = srgb_texel(i, j);
  return {srgb_to_linear(t[0] / 255.0), srgb_to_linear(t[1] / 255.0), srgb_to_linear(t[2] / 255.0)};
}

inline void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

inline std::vector<unsigned char> read_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_checker_png(const std::filesystem::path& file) {
  std::vector<unsigned char> pixels;
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i)
      for (unsigned char c : srgb_texel(i, j)) pixels.push_back(c);
  auto out = OIIO::ImageOutput::create(file.string());
  OIIO::ImageSpec spec(kSide, kSide, 3, OIIO::TypeDesc::UINT8);
  if (!out || !out->open(file.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) ||
      !out->close())
    throw std::runtime_error("cannot write " + file.string());
}

// The quad x, y in [-1, 1] at z = 0, facing +z, texture upright: OBJ's
// v = 0 is the image's bottom row.
inline void write_obj_quad(const std::filesystem::path& dir, const std::string& texture = "checker.png",
                           bool with_uvs = true) {
  write_text(dir / "quad.mtl", "newmtl checker\nKd 0.6 0.6 0.6\nmap_Kd " + texture + "\n");
  std::string obj = "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n";
  if (with_uvs)
    obj += "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl checker\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n";
  else
    obj += "usemtl checker\nf 1 2 3\nf 1 3 4\n";
  write_text(dir / "quad.obj", obj);
}

inline std::string base64(const std::vector<unsigned char>& bytes) {
  static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t n = (std::uint32_t{bytes[i]} << 16) | (i + 1 < bytes.size() ? bytes[i + 1] << 8 : 0) |
                            (i + 2 < bytes.size() ? bytes[i + 2] : 0);
    out += kDigits[(n >> 18) & 63];
    out += kDigits[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[n & 63] : '=';
  }
  return out;
}

// The same quad as glTF 2.0 (quad.gltf + quad.bin), glTF's UVs (v = 0 is
// the image's top row), baseColorFactor `factor`; `image_uri` is the image
// ("checker.png", or a data: URI to embed it).
inline void write_gltf_quad(const std::filesystem::path& dir, const std::string& image_uri = "checker.png",
                            const std::array<double, 3>& factor = {1, 1, 1}) {
  const float positions[12] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
  const float uvs[8] = {0, 1, 1, 1, 1, 0, 0, 0};
  const std::uint16_t indices[6] = {0, 1, 2, 0, 2, 3};
  std::string bin(sizeof positions + sizeof uvs + sizeof indices, '\0');
  std::memcpy(bin.data(), positions, sizeof positions);
  std::memcpy(bin.data() + sizeof positions, uvs, sizeof uvs);
  std::memcpy(bin.data() + sizeof positions + sizeof uvs, indices, sizeof indices);
  write_text(dir / "quad.bin", bin);
  const std::string f =
      std::to_string(factor[0]) + ", " + std::to_string(factor[1]) + ", " + std::to_string(factor[2]);
  write_text(dir / "quad.gltf", R"({
  "asset": {"version": "2.0"},
  "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2, "material": 0}]}],
  "materials": [{"name": "checker", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}, "baseColorFactor": [)" +
                                    f + R"(, 1]}}],
  "textures": [{"source": 0}],
  "images": [{"uri": ")" + image_uri +
                                    R"("}],
  "buffers": [{"uri": "quad.bin", "byteLength": 92}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 32},
                  {"buffer": 0, "byteOffset": 80, "byteLength": 12}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-1, -1, 0], "max": [1, 1, 0]},
    {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC2"},
    {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}]
}
)");
}

inline std::string png_data_uri(const std::filesystem::path& png) {
  return "data:image/png;base64," + base64(read_bytes(png));
}

}  // namespace pathcast::testing::textures
