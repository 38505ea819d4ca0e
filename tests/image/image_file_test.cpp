// Reading through the image module (image/image_file.h), in process: the
// module is found by PATHCAST_IMAGE_MODULE, which ctest sets for unit tests.
#include "image/image_file.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "image/image_module.h"
#include "image/png_encoder.h"

namespace pathcast::image {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(PATHCAST_BINARY_DIR) / "test-output" / "image";
  fs::create_directories(dir);
  return dir / name;
}

TEST(ImageModule, CandidatesAreTheVariableAloneWhenSet) {
  const char* set = std::getenv("PATHCAST_IMAGE_MODULE");
  ASSERT_NE(set, nullptr) << "run through ctest";
  EXPECT_EQ(module_candidates(), std::vector<std::string>{set});
  const std::string saved = set;
  ::unsetenv("PATHCAST_IMAGE_MODULE");
  const std::vector<std::string> found = module_candidates();
  ::setenv("PATHCAST_IMAGE_MODULE", saved.c_str(), 1);
  const fs::path exe_dir = fs::read_symlink("/proc/self/exe").parent_path();
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0], (exe_dir / "pathcast_oiio.so").string());
  EXPECT_EQ(found[1], (exe_dir.parent_path() / "lib" / "pathcast" / "pathcast_oiio.so").string());
}

TEST(ImageFile, ReadsAFileWeWroteAsFloatAnd8Bit) {
  // RGB: OIIO would premultiply the colour of an RGBA PNG by its alpha.
  std::vector<std::uint8_t> px(5 * 3 * 3);
  for (std::size_t i = 0; i < px.size(); ++i) px[i] = static_cast<std::uint8_t>(i * 17);
  const std::vector<unsigned char> png = encode_png(px.data(), 5, 3, 3);
  const fs::path file = scratch("rgb.png");
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(png.data()), png.size());
  std::string error;
  const auto in = ImageFile::open(file.string(), PC_OPEN_READER, &error);
  ASSERT_TRUE(in) << error;
  EXPECT_EQ(in->info().width, 5);
  EXPECT_EQ(in->info().height, 3);
  EXPECT_EQ(in->info().channels, 3);
  EXPECT_EQ(in->info().is_float, 0);
  EXPECT_EQ(std::string(in->info().format_name), "png");
  EXPECT_EQ(std::string(in->info().type_name), "uint8");
  EXPECT_EQ(in->info().r, 0);
  EXPECT_EQ(in->info().b, 2);
  std::vector<std::uint8_t> rg;  // a subset of the channels
  ASSERT_TRUE(in->read_u8(0, 2, rg, &error)) << error;
  ASSERT_EQ(rg.size(), 5u * 3u * 2u);
  for (std::size_t i = 0; i < 15; ++i)
    for (int c = 0; c < 2; ++c) ASSERT_EQ(rg[2 * i + c], px[3 * i + c]);
  // Decoded whole as float (as textures are): what OIIO's ImageBuf gives.
  const auto decoded = ImageFile::open_memory("x.png", png, PC_OPEN_DECODED, &error);
  ASSERT_TRUE(decoded) << error;
  std::vector<float> all;
  ASSERT_TRUE(decoded->read_float(0, 3, all, &error)) << error;
  OIIO::ImageBuf buf(file.string());
  ASSERT_TRUE(buf.read(0, 0, true, OIIO::TypeDesc::FLOAT));
  std::vector<float> theirs(px.size());
  ASSERT_TRUE(buf.get_pixels(buf.roi(), OIIO::TypeDesc::FLOAT, theirs.data()));
  EXPECT_EQ(all, theirs);
  for (std::size_t i = 0; i < px.size(); ++i) ASSERT_NEAR(all[i], px[i] / 255.0f, 1e-7f);
}

TEST(ImageFile, AnUnreadableFileIsNullWithTheReadersReasonOnOneLine) {
  const fs::path file = scratch("not_an_image.png");
  std::ofstream(file) << "this is not a PNG\n";
  for (PcOpenMode mode : {PC_OPEN_READER, PC_OPEN_DECODED}) {
    std::string error;
    EXPECT_FALSE(ImageFile::open(file.string(), mode, &error));
    EXPECT_FALSE(error.empty());
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    error.clear();
    EXPECT_FALSE(ImageFile::open(scratch("missing.png").string(), mode, &error));
    EXPECT_FALSE(error.empty());
  }
}

TEST(ImageFile, ReadsAnExrWithItsChannelNamesAsOiioDoes) {
  const fs::path file = scratch("rgbz.exr");
  {
    auto out = OIIO::ImageOutput::create(file.string());
    OIIO::ImageSpec spec(2, 2, 4, OIIO::TypeDesc::HALF);
    spec.channelnames = {"Z", "R", "G", "B"};
    const float px[16] = {1, 0.5f, 0.25f, 0.125f, 2, 1, 1, 1, 3, 0, 0, 0, 4, 8, 16, 32};
    ASSERT_TRUE(out && out->open(file.string(), spec) && out->write_image(OIIO::TypeDesc::FLOAT, px) &&
                out->close());
  }
  std::string error;
  const auto in = ImageFile::open(file.string(), PC_OPEN_READER, &error);
  ASSERT_TRUE(in) << error;
  EXPECT_EQ(std::string(in->info().format_name), "openexr");
  EXPECT_EQ(in->info().is_float, 1);
  auto in_oiio = OIIO::ImageInput::open(file.string());
  ASSERT_TRUE(in_oiio);
  EXPECT_EQ(in->info().r, in_oiio->spec().channelindex("R"));
  EXPECT_EQ(in->info().g, in_oiio->spec().channelindex("G"));
  EXPECT_EQ(in->info().b, in_oiio->spec().channelindex("B"));
  std::vector<float> mine, theirs(16);
  ASSERT_TRUE(in->read_float(0, 4, mine, &error));
  ASSERT_TRUE(in_oiio->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, theirs.data()));
  EXPECT_EQ(mine, theirs);
}

}  // namespace
}  // namespace pathcast::image
