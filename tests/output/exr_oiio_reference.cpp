#include "exr_oiio_reference.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/half.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstring>

#include "base/error.h"
#include "output/half_convert.h"

namespace pathcast::output {
namespace {

// Beauty is half: a radiance above the largest half (65504; a scene may
// have a sky or sun far brighter) saturates to it instead of becoming +inf,
// so no frame has a non-finite pixel.
half to_half(float v) { return half(std::min(v, kHalfMax)); }

// Points OIIO at an in-memory sink (the "oiio:ioproxy" open hint).
void use_memory_proxy(OIIO::ImageSpec& spec, OIIO::Filesystem::IOVecOutput& sink) {
  void* proxy = &sink;
  spec.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
}

std::vector<unsigned char> write_in_memory(const char* format, OIIO::ImageSpec spec, const void* pixels,
                                           OIIO::TypeDesc pixel_type) {
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput sink(bytes);
  use_memory_proxy(spec, sink);
  auto out = OIIO::ImageOutput::create(format);
  if (!out) {
    throw Error(ExitCode::Internal,
                std::string("OpenImageIO has no ") + format + " writer: " + OIIO::geterror());
  }
  // With a proxy the name is only a label; it is not recorded in the file.
  const std::string name = std::string("frame.") + format;
  if (!out->open(name, spec) || !out->write_image(pixel_type, pixels) || !out->close()) {
    throw Error(ExitCode::Internal,
                std::string("encoding ") + format + " in memory failed: " + out->geterror());
  }
  out.reset();
  return bytes;
}

}  // namespace

std::vector<unsigned char> encode_exr_oiio(const render::Film& film, const FrameMetadata& meta,
                                           scene::AovSet aovs) {
  check_film(film);
  if ((aovs.z && !film.held.z) || (aovs.normal && !film.held.normal) || (aovs.albedo && !film.held.albedo))
    throw Error(ExitCode::Internal, "EXR writer: the film does not hold the AOVs " + scene::to_string(aovs));
  // Pixels in the file's native per-channel types (half but Z), so OIIO
  // need not run its generic per-value conversion (measured ~15 % of the
  // EXR cost). half() rounds to nearest even, as OIIO would.
  std::vector<std::string> names = {"R", "G", "B", "A"};
  std::vector<OIIO::TypeDesc> formats(4, OIIO::TypeDesc::HALF);
  if (aovs.z) names.push_back("Z"), formats.push_back(OIIO::TypeDesc::FLOAT);
  if (aovs.normal)
    for (const char* c : {"N.X", "N.Y", "N.Z"}) names.push_back(c), formats.push_back(OIIO::TypeDesc::HALF);
  if (aovs.albedo)
    for (const char* c : {"albedo.R", "albedo.G", "albedo.B"})
      names.push_back(c), formats.push_back(OIIO::TypeDesc::HALF);
  std::size_t pixel_bytes = 0;
  for (const OIIO::TypeDesc& f : formats) pixel_bytes += f.size();
  const std::size_t n = film.pixel_count();
  std::vector<unsigned char> native(n * pixel_bytes);
  for (std::size_t i = 0; i < n; ++i) {
    unsigned char* p = &native[i * pixel_bytes];
    auto put_half = [&p](float v) {
      const half h = to_half(v);
      std::memcpy(p, &h, sizeof h);
      p += sizeof h;
    };
    for (int c = 0; c < 4; ++c) put_half(film.rgba[4 * i + c]);
    if (aovs.z) {
      std::memcpy(p, &film.depth[i], sizeof(float));
      p += sizeof(float);
    }
    if (aovs.normal)
      for (int c = 0; c < 3; ++c) put_half(film.normal[3 * i + c]);
    if (aovs.albedo)
      for (int c = 0; c < 3; ++c) put_half(film.albedo[3 * i + c]);
  }

  const int channels = static_cast<int>(names.size());
  OIIO::ImageSpec spec(film.width, film.height, channels, OIIO::TypeDesc::FLOAT);
  spec.channelnames = names;
  spec.channelformats = formats;
  spec.alpha_channel = 3;
  spec.z_channel = aovs.z ? 4 : -1;
  // ZIP (16 scan lines) at zlib level 1: lossless like the default level 4,
  // a few per cent larger, markedly cheaper to write (measured in the report).
  spec.attribute("compression", "zip:1");
  // An empty DateTime stops OIIO stamping the current time (docs/architecture.md#dependencies,
  // docs/outputs.md).
  spec.attribute("DateTime", "");

  spec.attribute("pathcast:frame", meta.frame);
  spec.attribute("pathcast:time", static_cast<float>(meta.time));
  const float position[3] = {float(meta.position.x), float(meta.position.y), float(meta.position.z)};
  spec.attribute("pathcast:position", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, OIIO::TypeDesc::VEC3), position);
  const float orientation[4] = {float(meta.orientation.w), float(meta.orientation.x),
                                float(meta.orientation.y), float(meta.orientation.z)};
  spec.attribute("pathcast:orientation", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 4), orientation);
  spec.attribute("pathcast:fov_deg", static_cast<float>(meta.fov_deg));
  // Imath stores row-vector matrices (translation in the last row); glm's
  // column-major memory of the column-vector matrix is exactly that layout.
  const glm::dmat4 w2c = world_to_camera(meta.position, meta.orientation);
  float matrix[16];
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) matrix[4 * col + row] = static_cast<float>(w2c[col][row]);
  spec.attribute("worldToCamera", OIIO::TypeMatrix44, matrix);
  spec.attribute("pathcast:orientation_method", meta.orientation_method);
  spec.attribute("pathcast:position_method", meta.position_method);
  spec.attribute("pathcast:version", meta.version);

  return write_in_memory("exr", std::move(spec), native.data(), OIIO::TypeDesc::UNKNOWN);
}

}  // namespace pathcast::output
