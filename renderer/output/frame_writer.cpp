#include "output/frame_writer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

#include "base/error.h"
#include "base/hash.h"
#include "image/png_encoder.h"
#include "output/atomic_file.h"
#include "output/exr_writer.h"
#include "output/half_convert.h"

namespace pathcast::output {

void check_film(const render::Film& film) {
  const std::size_t n = film.pixel_count();
  const scene::AovSet& held = film.held;
  if (film.width <= 0 || film.height <= 0 || film.rgba.size() != 4 * n ||
      film.depth.size() != (held.z ? n : 0) || film.normal.size() != (held.normal ? 3 * n : 0) ||
      film.albedo.size() != (held.albedo ? 3 * n : 0)) {
    throw Error(ExitCode::Internal, "frame writer: film buffers do not match its " +
                                        std::to_string(film.width) + "x" + std::to_string(film.height) +
                                        " size");
  }
}

FrameMetadata make_frame_metadata(int frame, const path::Pose& pose, std::string orientation_method,
                                  std::string position_method, std::string version) {
  FrameMetadata m;
  m.frame = frame;
  m.time = pose.t;
  m.position = pose.position;
  m.orientation = pose.orientation;
  m.fov_deg = pose.fov_deg;
  m.orientation_method = std::move(orientation_method);
  m.position_method = std::move(position_method);
  m.version = std::move(version);
  return m;
}

glm::dmat4 world_to_camera(const glm::dvec3& position, const glm::dquat& orientation) {
  const glm::dmat3 rt = glm::transpose(glm::mat3_cast(glm::normalize(orientation)));
  glm::dmat4 m(rt);
  m[3] = glm::dvec4(-(rt * position), 1.0);
  return m;
}

double linear_to_srgb(double v) {
  if (!(v > 0.0)) return 0.0;  // also NaN
  if (v >= 1.0) return 1.0;
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

namespace {

// v^(1/2.4) part of sRGB on [2^-9, 1), sampled at 1024 points per octave.
// Within one octave a float's value is linear in its bit pattern, so the
// low mantissa bits interpolate between neighbouring entries.
constexpr int kOctaves = 9, kCellBits = 10, kFracBits = 23 - kCellBits;
constexpr std::uint32_t kLowestBits = (127u - kOctaves) << 23;  // 2^-9 < 0.0031308

const std::vector<double>& srgb_table() {
  static const std::vector<double> table = [] {
    std::vector<double> t((kOctaves << kCellBits) + 1);
    for (std::size_t i = 0; i < t.size(); ++i) {
      const std::uint32_t bits = kLowestBits + (static_cast<std::uint32_t>(i) << kFracBits);
      float v;
      std::memcpy(&v, &bits, sizeof v);
      t[i] = 1.055 * std::pow(static_cast<double>(v), 1.0 / 2.4) - 0.055;
    }
    return t;
  }();
  return table;
}

}  // namespace

double linear_to_srgb_table(float v) {
  if (!(v > 0.0031308f)) return v > 0.0f ? 12.92 * v : 0.0;  // also NaN -> 0
  if (v >= 1.0f) return 1.0;
  std::uint32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  const std::uint32_t offset = bits - kLowestBits;
  const std::uint32_t cell = offset >> kFracBits;
  const double t = (offset & ((1u << kFracBits) - 1u)) * (1.0 / (1u << kFracBits));
  const std::vector<double>& table = srgb_table();
  return (1.0 - t) * table[cell] + t * table[cell + 1];
}

std::vector<std::uint8_t> to_srgb8(const float* pixels, int width, int height, int channels) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  std::size_t o = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float* p =
          pixels + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + x) * channels;
      const std::uint32_t base =
          lowbias32(static_cast<std::uint32_t>(x) * 0x9e3779b9u ^ lowbias32(static_cast<std::uint32_t>(y)));
      for (int c = 0; c < 3; ++c) {
        // Uniform noise in [0, 1) added before floor: E[q] = 255·s exactly.
        const double u = (lowbias32(base + static_cast<std::uint32_t>(c)) >> 8) * (1.0 / 16777216.0);
        const double q = std::floor(255.0 * linear_to_srgb_table(p[c]) + u);
        out[o++] = static_cast<std::uint8_t>(q < 0.0 ? 0.0 : (q > 255.0 ? 255.0 : q));
      }
    }
  }
  return out;
}

std::vector<unsigned char> encode_exr(const render::Film& film, const FrameMetadata& meta,
                                      const ExrEncoding& encoding) {
  return encode_exr_openexr(film, meta, encoding);
}

std::vector<unsigned char> encode_png(const render::Film& film, int compression_level) {
  check_film(film);
  const std::vector<std::uint8_t> rgb = to_srgb8(film.rgba.data(), film.width, film.height, 4);
  image::PngOptions options;
  options.level = compression_level;
  options.srgb = true;
  return image::encode_png(rgb.data(), film.width, film.height, 3, options);
}

std::vector<unsigned char> encode_frame(const render::Film& film, const FrameMetadata& meta,
                                        ImageFormat format, const ExrEncoding& exr) {
  return format == ImageFormat::Exr ? encode_exr(film, meta, exr) : encode_png(film);
}

void write_frame(const render::Film& film, const FrameMetadata& meta,
                 const std::vector<OutputTarget>& targets, const ExrEncoding& exr) {
  for (const OutputTarget& target : targets) {
    const std::vector<unsigned char> bytes = encode_frame(film, meta, target.format, exr);
    write_file_atomically(target.path, bytes);
  }
}

scene::AovSet aovs_to_store(const std::vector<OutputTarget>& targets, const ExrEncoding& exr) {
  for (const OutputTarget& target : targets)
    if (target.format == ImageFormat::Exr) return exr.aovs;
  return scene::AovSet::none();
}

}  // namespace pathcast::output
