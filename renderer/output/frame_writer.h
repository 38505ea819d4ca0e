// Frame output (docs/outputs.md): a Film is encoded in memory as EXR (the
// requested AOVs, docs/aovs.md, plus camera metadata) and/or PNG (8-bit sRGB preview), then written
// atomically. The encoding is a pure function of the Film and the metadata: no time stamps, host names or
// paths, so the same frame is the same bytes anywhere.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <string>
#include <vector>

#include "image/png_encoder.h"
#include "output/exr_encoding.h"
#include "output/output_pattern.h"
#include "path/camera_path.h"
#include "render/film.h"

namespace pathcast::output {

// What an EXR records about the frame (docs/outputs.md).
struct FrameMetadata {
  int frame = 0;                               // k of docs/motion.md#frames-and-time
  double time = 0.0;                           // t_k, seconds
  glm::dvec3 position{0.0};                    // camera position, world
  glm::dquat orientation{1.0, 0.0, 0.0, 0.0};  // camera -> world, (w, x, y, z)
  double fov_deg = 50.0;                       // vertical field of view
  std::string orientation_method;              // e.g. "squad"
  std::string position_method;                 // e.g. "bezier"
  std::string version;                         // pathcast version
};

// The metadata of frame `frame` shown at `pose`.
FrameMetadata make_frame_metadata(int frame, const path::Pose& pose, std::string orientation_method,
                                  std::string position_method, std::string version);

// Throws Error 70 unless the film's buffers match its width x height.
void check_film(const render::Film& film);

// The inverse of the camera-to-world transform [R(q) | p]: R^T (x - p).
// Camera space is docs/motion.md#conventions' (looks down -Z, +Y up), so Z = -z_camera.
glm::dmat4 world_to_camera(const glm::dvec3& position, const glm::dquat& orientation);

// The sRGB transfer function (IEC 61966-2-1) on [0, 1]; clamps outside.
double linear_to_srgb(double linear);
// The same from a table (pow costs most of a 720p PNG otherwise); agrees
// with linear_to_srgb to ~1e-7, far below the 1/255 quantisation step.
double linear_to_srgb_table(float linear);

// 8-bit sRGB RGB of the first three channels of each pixel of a linear
// image with `channels` floats per pixel: transfer function, then dithered
// quantisation whose noise is a fixed hash of (x, y, channel) — deterministic
// for any thread or frame order, unbiased on average. NaN maps to 0.
std::vector<std::uint8_t> to_srgb8(const float* pixels, int width, int height, int channels);

// libdeflate level for PNG (image/png_encoder.h; measured in
// BENCHMARKS.md#png-encoding).
inline constexpr int kPngCompressionLevel = image::kPngLevel;

// EXR: half R G B A, then the passes of `encoding.aovs` (float Z, half
// N.X N.Y N.Z, half albedo.R albedo.G albedo.B; default Z alone), ZIP (zlib
// level 1) unless told otherwise, the metadata of docs/outputs.md; written
// with OpenEXR directly (exr_writer.h). Throws Error 70 if OpenEXR fails.
std::vector<unsigned char> encode_exr(const render::Film& film, const FrameMetadata& meta,
                                      const ExrEncoding& encoding = {});
// PNG: 8-bit sRGB RGB, opaque (the sky colour is already in RGB where A = 0),
// tagged sRGB; our own encoder (image/png_encoder.h).
std::vector<unsigned char> encode_png(const render::Film& film, int compression_level = kPngCompressionLevel);
std::vector<unsigned char> encode_frame(const render::Film& film, const FrameMetadata& meta,
                                        ImageFormat format, const ExrEncoding& exr = {});

// Encodes and atomically writes each target (atomic_file.h). Throws Error 73
// naming the file when it cannot be written.
void write_frame(const render::Film& film, const FrameMetadata& meta,
                 const std::vector<OutputTarget>& targets, const ExrEncoding& exr = {});

// The AOV buffers a film must hold for these targets: `exr.aovs` if one is
// an EXR, else none (a PNG reads the beauty alone).
scene::AovSet aovs_to_store(const std::vector<OutputTarget>& targets, const ExrEncoding& exr);

}  // namespace pathcast::output
