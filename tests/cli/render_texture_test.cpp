// A textured OBJ quad through the real binary: `info` lists its texture,
// `render` writes the texture into the albedo AOV at the expected pixels,
// the same bytes for any --threads, and a missing texture is exit 66 with
// one line naming the mesh and the texture, before any output.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "../scene/texture_fixtures.h"
#include "run_pathcast.h"

namespace fs = std::filesystem;
using namespace pathcast::testing::textures;
using namespace pathcast::testing;

namespace {

// The quad seen face on from z = 2 with a 90° lens at 72×72: texel (i, j)'s
// centre is the centre of pixel (22 + 9i, 22 + 9j).
fs::path textured_scene(const std::string& name) {
  const fs::path dir = fs::path(pathcast::testing::scratch_dir()) / ("texture_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir / "meshes");
  write_checker_png(dir / "meshes" / "checker.png");
  write_obj_quad(dir / "meshes");
  write_text(dir / "scene.yaml",
             "scene: 1\nrender: {width: 72, height: 72, integrator: albedo, ao_samples: 0}\n"
             "objects:\n  - mesh: meshes/quad.obj\n");
  write_text(
      dir / "path.yaml",
      "camera-path: 1\nfps: 1\nkeys:\n  - {t: 0, position: [0, 0, 2], quat_wxyz: [1, 0, 0, 0], fov_deg: 90}\n"
      "  - {t: 1, position: [0, 0, 2], quat_wxyz: [1, 0, 0, 0], fov_deg: 90}\n");
  return dir;
}

std::vector<float> read_channels(const fs::path& exr, const std::vector<std::string>& names) {
  auto in = OIIO::ImageInput::open(exr.string());
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<float> all(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data());
  std::vector<float> out;
  for (int p = 0; p < spec.width * spec.height; ++p)
    for (const std::string& n : names)
      out.push_back(all[static_cast<std::size_t>(p) * spec.nchannels + spec.channelindex(n)]);
  return out;
}

}  // namespace

TEST(TextureCli, InfoListsTheTexture) {
  const fs::path dir = textured_scene("info");
  const auto r = run_pathcast({"info", (dir / "scene.yaml").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("textures     1 ("), std::string::npos) << r.out;
  EXPECT_NE(
      r.out.find((dir / "meshes" / "checker.png").string() + "  4x4, 3 levels, 3 channels uint8 sRGB\n"),
      std::string::npos)
      << r.out;
}

TEST(TextureCli, AlbedoShowsTheTextureAndThreadsDoNotChangeABit) {
  const fs::path dir = textured_scene("render");
  const std::string scene = (dir / "scene.yaml").string(), path = (dir / "path.yaml").string();
  for (const char* threads : {"1", "2"}) {
    const auto r = run_pathcast({"render", scene, path, "-o",
                                 (dir / ("t" + std::string(threads)) / "f_####.exr").string(), "--frames",
                                 "0", "--threads", threads, "--aovs", "albedo", "--quiet"});
    ASSERT_EQ(r.status, 0) << r.err;
  }
  EXPECT_EQ(textures::read_bytes(dir / "t1" / "f_0000.exr"), textures::read_bytes(dir / "t2" / "f_0000.exr"));
  const std::vector<float> albedo =
      read_channels(dir / "t1" / "f_0000.exr", {"albedo.R", "albedo.G", "albedo.B"});
  ASSERT_EQ(albedo.size(), 3u * 72 * 72);
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i) {
      const std::size_t p = static_cast<std::size_t>(22 + 9 * j) * 72 + (22 + 9 * i);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(albedo[3 * p + c], linear_texel(i, j)[c], 2e-3)
            << "texel " << i << ", " << j << " channel " << c;
    }
}

TEST(TextureCli, MissingTextureIsOneLineExit66BeforeAnyOutput) {
  const fs::path dir = textured_scene("missing");
  fs::remove(dir / "meshes" / "checker.png");
  const std::string scene = (dir / "scene.yaml").string();
  const auto r = run_pathcast(
      {"render", scene, (dir / "path.yaml").string(), "-o", (dir / "out" / "f_####.png").string()});
  EXPECT_EQ(r.status, 66);
  const auto lines = lines_of(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0], "pathcast: " + scene + ":4:5: " + (dir / "meshes" / "quad.obj").string() +
                          ": material 'checker': base-colour texture not found: 'checker.png' (" +
                          (dir / "meshes" / "checker.png").string() +
                          "); texture paths are relative to the mesh file");
  EXPECT_FALSE(fs::exists(dir / "out"));
}
