// Mesh import through assimp: every supported format from tiny files written
// here, the Stanford bunny, node transforms, material colours and validation.
#include "scene/mesh_import.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <initializer_list>
#include <string>
#include <vector>

#include "scene/geometry.h"
#include "scene/obj_check.h"
#include "scene/ply_check.h"

namespace pathcast::scene {
namespace {

namespace fs = std::filesystem;

fs::path scratch_dir() {
  const fs::path dir = fs::path(PATHCAST_BINARY_DIR) / "test-scratch" / "mesh_import";
  fs::create_directories(dir);
  return dir;
}

std::string write_file(const std::string& name, const std::string& content) {
  const fs::path path = scratch_dir() / name;
  std::ofstream(path, std::ios::binary) << content;
  return path.string();
}

std::size_t triangles(const ImportedMesh& m) {
  std::size_t n = 0;
  for (const auto& p : m.parts) n += p.triangle_count();
  return n;
}

double total_area(const ImportedMesh& m) {
  double area = 0;
  for (const auto& p : m.parts)
    for (std::size_t t = 0; t < p.triangle_count(); ++t) {
      const glm::dvec3 a = p.vertex(p.indices[3 * t]), b = p.vertex(p.indices[3 * t + 1]),
                       c = p.vertex(p.indices[3 * t + 2]);
      area += 0.5 * glm::length(glm::cross(b - a, c - a));
    }
  return area;
}

void expect_data_error(const std::string& path, const std::string& fragment,
                       ExitCode code = ExitCode::DataError) {
  try {
    import_mesh(path);
    ADD_FAILURE() << "expected an error for " << path;
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), code) << e.formatted();
    EXPECT_NE(e.formatted().find(fs::path(path).filename().string()), std::string::npos) << e.formatted();
    EXPECT_NE(e.formatted().find(fragment), std::string::npos) << e.formatted();
  }
}

TEST(MeshImport, StanfordBunny) {
  const std::string bunny = "/usr/share/glmark2/models/bunny.obj";
  if (!fs::exists(bunny)) GTEST_SKIP() << "glmark2-data is not installed (scripts/setup.sh installs it)";
  const ImportedMesh m = import_mesh(bunny);
  ASSERT_EQ(m.parts.size(), 1u);
  // The file has 69 666 faces; a few of them may be degenerate and dropped.
  EXPECT_EQ(triangles(m) + m.degenerate_dropped, 69'666u);
  EXPECT_GT(triangles(m), 60'000u);
  EXPECT_EQ(m.parts[0].color, kDefaultColor);  // no material: the default grey
  for (const auto& p : m.parts) EXPECT_NO_THROW(validate_mesh(p, "bunny"));
}

TEST(MeshImport, ObjWithMaterialAndAQuad) {
  write_file("tiny.mtl", "newmtl red\nKd 0.9 0.1 0.1\n");
  const std::string path = write_file("tiny.obj",
                                      "mtllib tiny.mtl\nv 0 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\nv 0 0 5\n"
                                      "usemtl red\nf 1 2 3 4\nf 1 4 5\n");
  const ImportedMesh m = import_mesh(path);
  EXPECT_EQ(triangles(m), 3u);  // the quad is triangulated
  ASSERT_EQ(m.parts.size(), 1u);
  EXPECT_NEAR(m.parts[0].color.r, 0.9, 1e-6);
  EXPECT_NEAR(m.parts[0].color.g, 0.1, 1e-6);
  EXPECT_NEAR(total_area(m), 2.0 + 2.5, 1e-6);
}

// A small mesh in each text format, and what its import holds.
struct TextMesh {
  const char* file;
  const char* text;
  std::size_t triangles;
  double area;
};
const TextMesh kTextMeshes[] = {
    {"tiny.ply",
     "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
     "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
     "end_header\n0 0 0\n3 0 0\n3 3 0\n0 3 0\n4 0 1 2 3\n",
     2, 9.0},
    {"tiny.stl",
     "solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 4 0 0\n"
     "  vertex 0 4 0\n endloop\nendfacet\nendsolid t\n",
     1, 8.0},
    {"tiny.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 2 3\n", 2, 1.0},
};

TEST(MeshImport, AsciiPlyStlAndOff) {
  for (const TextMesh& c : kTextMeshes) {
    SCOPED_TRACE(c.file);
    const ImportedMesh m = import_mesh(write_file(c.file, c.text));
    EXPECT_EQ(triangles(m), c.triangles);
    EXPECT_NEAR(total_area(m), c.area, 1e-6);
  }
}

// A glTF 2.0 document with one triangle, a base colour and a node that
// translates its child, which holds the mesh, by (5, 0, 0) and scales by 2.
std::string gltf_json(const std::string& buffer_uri, std::size_t buffer_bytes) {
  std::string uri = buffer_uri.empty() ? "" : "\"uri\": \"" + buffer_uri + "\", ";
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
 "nodes": [{"translation": [5, 0, 0], "children": [1]}, {"scale": [2, 2, 2], "mesh": 0}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
 "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.1, 0.2, 0.3, 1.0]}}],
 "buffers": [{)" +
         uri + "\"byteLength\": " + std::to_string(buffer_bytes) + R"(}],
 "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
               {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}]})";
}

std::string triangle_buffer() {
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::uint16_t indices[4] = {0, 1, 2, 0};  // padded to 4-byte alignment
  std::string bytes(reinterpret_cast<const char*>(positions), sizeof positions);
  bytes.append(reinterpret_cast<const char*>(indices), sizeof indices);
  return bytes;  // 44 bytes
}

std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8 | (unsigned char)in[i + 2];
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], k[v & 63]};
  }
  if (i + 1 == in.size()) {
    const unsigned v = (unsigned char)in[i] << 16;
    out += {k[v >> 18], k[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == in.size()) {
    const unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8;
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], '='};
  }
  return out;
}

void expect_gltf_triangle(const ImportedMesh& m) {
  ASSERT_EQ(triangles(m), 1u);
  const TriangleMesh& p = m.parts[0];
  EXPECT_NEAR(p.color.r, 0.1, 1e-6);
  EXPECT_NEAR(p.color.b, 0.3, 1e-6);
  // Node transforms: scale 2 then translate (5, 0, 0).
  EXPECT_NEAR(glm::length(p.vertex(p.indices[0]) - glm::dvec3(5, 0, 0)), 0.0, 1e-6);
  EXPECT_NEAR(glm::length(p.vertex(p.indices[1]) - glm::dvec3(7, 0, 0)), 0.0, 1e-6);
  EXPECT_NEAR(total_area(m), 2.0, 1e-6);
}

TEST(MeshImport, GltfWithEmbeddedBufferAndNodeTransforms) {
  const std::string buffer = triangle_buffer();
  const std::string path = write_file(
      "tiny.gltf", gltf_json("data:application/octet-stream;base64," + base64(buffer), buffer.size()));
  expect_gltf_triangle(import_mesh(path));
}

TEST(MeshImport, BinaryGlb) {
  std::string json = gltf_json("", triangle_buffer().size());
  while (json.size() % 4) json += ' ';
  const std::string bin = triangle_buffer();  // 44 bytes, already a multiple of 4
  const auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  const std::string glb = "glTF" + u32(2) + u32(12 + 8 + json.size() + 8 + bin.size()) + u32(json.size()) +
                          "JSON" + json + u32(bin.size()) + std::string("BIN\0", 4) + bin;
  expect_gltf_triangle(import_mesh(write_file("tiny.glb", glb)));
}

TEST(MeshImport, DegenerateTrianglesAreDroppedAndCounted) {
  const std::string path =
      write_file("degenerate.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 2 4\nf 2 2 3\n");
  const ImportedMesh m = import_mesh(path);
  EXPECT_EQ(triangles(m), 1u);
  EXPECT_EQ(m.degenerate_dropped, 2u);
}

TEST(MeshImport, OnlyDegenerateTrianglesIsAnError) {
  expect_data_error(write_file("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"), "zero area");
}

TEST(MeshImport, MissingFileIsNoInput) {
  expect_data_error((scratch_dir() / "no-such-mesh.obj").string(), "cannot open", ExitCode::NoInput);
}

TEST(MeshImport, UnreadableContentIsADataError) {
  expect_data_error(write_file("garbage.ply", "ply\nthis is not a ply file\n"), "cannot read mesh");
  expect_data_error(write_file("empty.obj", ""), "");
}

TEST(MeshImport, IndexOutOfRangeIsADataError) {
  expect_data_error(write_file("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"), "");
  expect_data_error(write_file("range.ply",
                               "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                               "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                               "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n"),
                    "");
}

TEST(MeshImport, NonFiniteVertexIsADataError) {
  expect_data_error(write_file("nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n"), "");
}

}  // namespace
}  // namespace pathcast::scene

namespace pathcast::scene {
namespace {

// Assimp 5.2's PLY reader crashed (SIGSEGV) or never returned on these
// (found by the bad-input catalogue, tests/data/scenes/bad/mesh_ply_*.yaml);
// scene/ply_check.h refuses them first.
const std::string kPlyHead =
    "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";

std::string floats(std::initializer_list<float> v) {
  std::string s;
  for (float f : v) s.append(reinterpret_cast<const char*>(&f), sizeof f);
  return s;
}

TEST(PlyCheck, ACompleteBinaryFileImports) {
  std::string body = floats({0, 0, 0, 1, 0, 0, 0, 1, 0});
  body += '\3';
  for (std::int32_t i : {0, 1, 2}) body.append(reinterpret_cast<const char*>(&i), 4);
  const std::string path = write_file("complete.ply", kPlyHead + body);
  EXPECT_EQ(ply_structure_problem(path), "");
  EXPECT_EQ(import_mesh(path).parts.at(0).triangle_count(), 1u);
}

TEST(PlyCheck, ABinaryBodyShorterThanItsHeaderIsRefused) {
  // The vertices are there, the face list is cut after its length byte.
  const std::string path = write_file("short.ply", kPlyHead + floats({0, 0, 0, 1, 0, 0, 0, 1, 0}) + "\3");
  EXPECT_NE(ply_structure_problem(path).find("shorter than its header says (element 'face' of 1"),
            std::string::npos);
  expect_data_error(path, "cannot read mesh: binary PLY body shorter");
  expect_data_error(write_file("no_vertices.ply", kPlyHead + floats({0, 0})), "element 'vertex' of 3");
}

TEST(PlyCheck, AHeaderWithoutEndHeaderIsRefusedInsteadOfHanging) {
  expect_data_error(
      write_file("ascii_open.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"),
      "PLY header without 'end_header' (the file ends first)");
  expect_data_error(
      write_file("binary_garbage.ply", "ply\nformat binary_little_endian 1.0\n\x01\x02 garbage\n"),
      "PLY header line 3: unexpected");
}

TEST(PlyCheck, BadHeaderLinesAndNegativeListLengths) {
  expect_data_error(write_file("format.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n"),
                    "unknown format 'binary_middle_endian'");
  expect_data_error(write_file("count.ply", "ply\nformat ascii 1.0\nelement vertex -3\nend_header\n"),
                    "expected 'element NAME COUNT'");
  expect_data_error(write_file("orphan.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n"),
                    "a property before any element");
  expect_data_error(write_file("extra.ply",
                               "ply\nformat ascii 1.0\nelement vertex 1\n"
                               "property float property float x\nend_header\n0\n"),
                    "PLY header line 4: expected 'property TYPE NAME'");
  expect_data_error(write_file("two_formats.ply",
                               "ply\nformat binary_big_endian 1.0ply\nformat ascii 1.0\n"
                               "element vertex 1\nproperty float x\nend_header\n0\n"),
                    "PLY header line 2: expected 'format binary_big_endian 1.0'");
  expect_data_error(write_file("two_formats_b.ply",
                               "ply\nformat binary_big_endian 1.0\nformat ascii 1.0\n"
                               "element vertex 1\nproperty float x\nend_header\n0\n"),
                    "PLY header line 3: a second 'format' line");
  // More than the word on the end_header line: assimp would start the body
  // at a different byte than the check does.
  expect_data_error(write_file("end_header_tail.ply",
                               "ply\nformat binary_big_endian 1.0\nelement face 1\n"
                               "property list uchar int vertex_ids\nend_header\v\v\n"),
                    "PLY header line 5: expected 'end_header' alone on its line");
  // Assimp would read "vertex_indices" up to the NUL, we a longer word.
  expect_data_error(
      write_file("nul.ply", std::string("ply\nformat ascii 1.0\nelement face 1\n"
                                        "property list uchar int vertex_indices\0x\nend_header\n",
                                        88)),
      "PLY header line 4: a NUL byte in the header");
  std::string head = kPlyHead;
  head.replace(head.find("list uchar"), 10, "list char");
  std::string body = floats({0, 0, 0, 1, 0, 0, 0, 1, 0});
  body += static_cast<char>(-3);
  expect_data_error(write_file("negative.ply", head + body), "a negative list length in element 'face'");
}

// Assimp aborts (an assertion in its triangulation) on a face without a
// vertex, and crashes triangulating a polygon with an index out of range,
// binary or ASCII (found by fuzz/fuzz_ply_check.cpp); one index (a point) is
// fine for it, so is an empty list of another property.
TEST(PlyCheck, FacesAssimpCannotTriangulateAreRefusedInsteadOfCrashing) {
  std::string body = floats({0, 0, 0, 1, 0, 0, 0, 1, 0});
  body += '\0';
  expect_data_error(write_file("empty_face.ply", kPlyHead + body), "PLY face 0 has no vertex indices");
  const std::string ascii_head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 2\nproperty list uchar int vertex_indices\nproperty list uchar float texcoord\n"
      "end_header\n0 0 0\n1 0 0\n0 1 0\n";
  expect_data_error(write_file("empty_face_ascii.ply", ascii_head + "3 0 1 2 0\n0 0\n"),
                    "PLY face 1 has no vertex indices");
  expect_data_error(write_file("garbage_count_ascii.ply", ascii_head + "3 0 1 2 0\nx1 0 0\n"),
                    "PLY face 1: expected the number of its vertex indices, found 'x1'");
  // Assimp reads the vertices a face names before its indices are checked:
  // one out of range, or a word it misreads as a number, crashed it.
  expect_data_error(write_file("quad_out_of_range_ascii.ply", ascii_head + "3 0 1 2 0\n4 0 1 2 9 0\n"),
                    "PLY face 1 uses vertex 9, but there are only 3 vertices");
  std::string quad_head = kPlyHead;
  std::string quad = floats({0, 0, 0, 1, 0, 0, 0, 1, 0}) + '\4';
  for (std::int32_t i : {0, 1, 2, 70000}) quad.append(reinterpret_cast<const char*>(&i), 4);
  expect_data_error(write_file("quad_out_of_range.ply", quad_head + quad),
                    "PLY face 0 uses vertex 70000, but there are only 3 vertices");
  // A binary triangle's indices are read by assimp's post-processing: one far
  // out of range crashed it (fuzz/corpus/fuzz_ply_check/binary_triangle_index_out_of_range.ply).
  std::string triangle = floats({0, 0, 0, 1, 0, 0, 0, 1, 0}) + '\3';
  for (std::int32_t i : {0, 1, -256}) triangle.append(reinterpret_cast<const char*>(&i), 4);
  expect_data_error(write_file("triangle_out_of_range.ply", quad_head + triangle),
                    "PLY face 0 uses vertex -256, but there are only 3 vertices");
  expect_data_error(write_file("triangle_not_an_index_ascii.ply", ascii_head + "3 0-2 1 0\n3 0 1 2 0\n"),
                    "PLY face 0: expected a vertex index (a whole number from 0), found '0-2'");
  expect_data_error(write_file("faces_missing_ascii.ply", ascii_head + "3 0 1 2 0\n"),
                    "PLY face 1 is missing: the file ends first");
  const std::string fine = write_file("point_face_ascii.ply", ascii_head + "3 0 1 2 0\n1 0 2 0.5 0.5\n");
  EXPECT_EQ(ply_structure_problem(fine), "");
  EXPECT_EQ(import_mesh(fine).parts.at(0).triangle_count(), 1u);
}

// Assimp's MTL reader writes a material statement before any `newmtl`
// through a null pointer (found by fuzz/fuzz_obj_mtl.cpp): the OBJ check
// refuses it with its place, in the named library and in the one assimp
// falls back to (the OBJ's own name with .mtl) when the named one is missing.
TEST(ObjCheck, AMaterialStatementBeforeAnyMaterialIsRefusedInsteadOfCrashing) {
  const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n";
  write_file("early_kd.mtl", "# comment\n\nKd 1 0 0\nnewmtl red\n");
  const std::string named = write_file("early_kd.obj", "mtllib early_kd.mtl\n" + triangle);
  EXPECT_EQ(obj_material_problem(named),
            "material library 'early_kd.mtl' line 3: 'Kd' before any 'newmtl' (a material statement needs a "
            "material)");
  expect_data_error(named, "cannot read mesh: material library 'early_kd.mtl' line 3");
  write_file("fallback.mtl", "map_Kd tiny.png\n");
  const std::string fallback = write_file("fallback.obj", "mtllib not_there.mtl\n" + triangle);
  EXPECT_EQ(obj_material_problem(fallback),
            "material library 'fallback.mtl' line 1: 'map_Kd' before any 'newmtl' (a material statement "
            "needs a material)");
  write_file("fine.mtl", "# made by hand\nnewmtl red\nKd 1 0 0\n");
  const std::string fine = write_file("fine.obj", "mtllib fine.mtl\n" + triangle);
  EXPECT_EQ(obj_material_problem(fine), "");
  EXPECT_EQ(import_mesh(fine).parts.at(0).triangle_count(), 1u);
}

}  // namespace
}  // namespace pathcast::scene
