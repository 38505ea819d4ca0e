// Base-colour textures on the scene side: decoding (sRGB -> linear, MIP
// chain) and what mesh import takes from OBJ/MTL and glTF materials.
#include <OpenImageIO/half.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "scene/geometry.h"
#include "scene/mesh_import.h"
#include "scene/texture_image.h"
#include "texture_fixtures.h"

namespace fs = std::filesystem;
using namespace pathcast;
using namespace pathcast::testing::textures;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::path(PATHCAST_BINARY_DIR) / "test-scratch" / ("texture_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

float texel(const scene::TextureImage::Level& l, int x, int y, int c) {
  half h;
  h.setBits(l.rgb[3 * (static_cast<std::size_t>(y) * l.width + x) + c]);
  return h;
}

void expect_checker(const scene::TextureImage& image) {
  ASSERT_EQ(image.width(), kSide);
  ASSERT_EQ(image.height(), kSide);
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(texel(image.levels[0], i, j, c), linear_texel(i, j)[c], 1e-3);
}

}  // namespace

TEST(TextureImage, SrgbPngIsDecodedToLinearWithItsMipChain) {
  const fs::path dir = fresh_dir("decode");
  write_checker_png(dir / "checker.png");
  const auto image = scene::load_texture_file((dir / "checker.png").string());
  EXPECT_TRUE(image->srgb);
  EXPECT_EQ(image->source_channels, 3);
  expect_checker(*image);
  ASSERT_EQ(image->levels.size(), 3u);  // 4x4, 2x2, 1x1
  // Level 1 texel (1, 0) averages level-0 texels (2..3, 0..1), in linear light.
  double sum = 0;
  for (int j = 0; j < 2; ++j)
    for (int i = 2; i < 4; ++i) sum += linear_texel(i, j)[0];
  EXPECT_NEAR(texel(image->levels[1], 1, 0, 0), sum / 4, 1e-3);
  // The same file is decoded once.
  EXPECT_EQ(scene::load_texture_file((dir / "checker.png").string()), image);
}

TEST(TextureImage, EmbeddedPngBytesDecodeLikeTheFile) {
  const fs::path dir = fresh_dir("bytes");
  write_checker_png(dir / "checker.png");
  const auto bytes = read_bytes(dir / "checker.png");
  expect_checker(*scene::load_texture_bytes("embedded", bytes, "png"));
}

TEST(TextureImage, NotAnImageIsADataError) {
  const fs::path dir = fresh_dir("garbage");
  write_text(dir / "garbage.png", "this is not a PNG");
  try {
    scene::load_texture_file((dir / "garbage.png").string());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::DataError);
    EXPECT_EQ(e.message().rfind("cannot read image: ", 0), 0u) << e.message();
    EXPECT_EQ(e.message().find('\n'), std::string::npos) << e.message();
  }
}

TEST(TexturedMeshImport, ObjMapKdGivesTheTextureAndOpenGlUvs) {
  const fs::path dir = fresh_dir("obj");
  write_checker_png(dir / "checker.png");
  write_obj_quad(dir);
  const scene::ImportedMesh m = scene::import_mesh((dir / "quad.obj").string());
  ASSERT_EQ(m.parts.size(), 1u);
  const scene::TriangleMesh& part = m.parts[0];
  ASSERT_TRUE(part.texture);
  expect_checker(*part.texture);
  EXPECT_EQ(part.color, glm::dvec3(1.0));  // map_Kd replaces Kd
  ASSERT_EQ(part.uvs.size(), 2 * part.vertex_count());
  for (std::size_t v = 0; v < part.vertex_count(); ++v) {  // u = (x + 1) / 2, v = (y + 1) / 2
    EXPECT_FLOAT_EQ(part.uvs[2 * v], (part.vertex(v).x + 1) / 2);
    EXPECT_FLOAT_EQ(part.uvs[2 * v + 1], (part.vertex(v).y + 1) / 2);
  }
  // Without textures (the object has its own colour): nothing is read.
  const scene::ImportedMesh plain = scene::import_mesh((dir / "quad.obj").string(), false);
  EXPECT_FALSE(plain.parts[0].texture);
  EXPECT_TRUE(plain.parts[0].uvs.empty());
}

TEST(TexturedMeshImport, GltfUvsAreFlippedToOpenGlAndTheFactorKept) {
  const fs::path dir = fresh_dir("gltf");
  write_checker_png(dir / "checker.png");
  write_gltf_quad(dir, "checker.png", {1.0, 0.5, 0.25});
  const scene::ImportedMesh m = scene::import_mesh((dir / "quad.gltf").string());
  ASSERT_EQ(m.parts.size(), 1u);
  const scene::TriangleMesh& part = m.parts[0];
  ASSERT_TRUE(part.texture);
  EXPECT_NEAR(part.color.y, 0.5, 1e-6);
  EXPECT_NEAR(part.color.z, 0.25, 1e-6);
  for (std::size_t v = 0; v < part.vertex_count(); ++v) {  // the same UVs as the OBJ: assimp flips glTF's v
    EXPECT_NEAR(part.uvs[2 * v], (part.vertex(v).x + 1) / 2, 1e-6);
    EXPECT_NEAR(part.uvs[2 * v + 1], (part.vertex(v).y + 1) / 2, 1e-6);
  }
}

TEST(TexturedMeshImport, GltfEmbeddedImageIsDecoded) {
  const fs::path dir = fresh_dir("embedded");
  write_checker_png(dir / "checker.png");
  write_gltf_quad(dir, png_data_uri(dir / "checker.png"));
  fs::remove(dir / "checker.png");
  const scene::ImportedMesh m = scene::import_mesh((dir / "quad.gltf").string());
  ASSERT_TRUE(m.parts.at(0).texture);
  expect_checker(*m.parts[0].texture);
}

TEST(TexturedMeshImport, MissingTextureIsNoInputNamingMeshAndTexture) {
  const fs::path dir = fresh_dir("missing");
  write_obj_quad(dir, "textures/gone.png");
  const std::string mesh = (dir / "quad.obj").string();
  try {
    scene::import_mesh(mesh);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::NoInput);
    EXPECT_EQ(e.where().file, mesh);
    EXPECT_EQ(e.message(), "material 'checker': base-colour texture not found: 'textures/gone.png' (" +
                               (dir / "textures/gone.png").string() +
                               "); texture paths are relative to the mesh file");
  }
}

TEST(TexturedMeshImport, TextureThatIsNotAnImageIsADataError) {
  const fs::path dir = fresh_dir("bad_image");
  write_text(dir / "checker.png", "not a png");
  write_obj_quad(dir);
  try {
    scene::import_mesh((dir / "quad.obj").string());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::DataError);
    EXPECT_EQ(
        e.message().rfind("material 'checker': base-colour texture 'checker.png': cannot read image: ", 0),
        0u)
        << e.message();
  }
}

TEST(TexturedMeshImport, TexturedMeshWithoutUvsIsADataError) {
  const fs::path dir = fresh_dir("no_uvs");
  write_checker_png(dir / "checker.png");
  write_obj_quad(dir, "checker.png", /*with_uvs=*/false);
  try {
    scene::import_mesh((dir / "quad.obj").string());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::DataError);
    EXPECT_NE(e.message().find("has a base-colour texture, but the mesh has no texture coordinates"),
              std::string::npos)
        << e.message();
  }
}
