// Shared fixtures for the plot tests: a small orbit-like camera path with
// uneven key times (slerp's angular velocity jumps at every key), output
// folders under the build tree, and image helpers.
#pragma once

#include <OpenImageIO/imagebuf.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "image/raster.h"
#include "path/camera_path.h"
#include "path/keyframes.h"
#include "plot/plot_motion.h"

namespace pathcast::plot::testing {

// The look_at orientation of docs/formats.md#orientation-forms: basis columns (r, u, −f).
inline glm::dquat look_at(glm::dvec3 eye, glm::dvec3 target, glm::dvec3 up = {0, 1, 0}) {
  const glm::dvec3 f = glm::normalize(target - eye);
  const glm::dvec3 r = glm::normalize(glm::cross(f, up));
  const glm::dvec3 u = glm::cross(r, f);
  return glm::normalize(glm::quat_cast(glm::dmat3(r, u, -f)));
}

// Five keys around the origin at uneven times, looking at a wandering target.
inline path::PathSpec orbit_spec() {
  path::PathSpec s;
  s.fps = 24;
  const double times[] = {0.0, 1.5, 2.5, 4.5, 6.0};
  const glm::dvec3 eyes[] = {{0, 1.6, 6}, {5, 2.2, 2}, {3, 1.2, -4}, {-4, 2.8, -3}, {-5, 1.6, 3}};
  const glm::dvec3 targets[] = {{0, 1, 0}, {0, 0.5, 0}, {1, 1, 0}, {0, 1.5, 1}, {0, 1, 0}};
  for (int i = 0; i < 5; ++i) {
    path::Keyframe k;
    k.t = times[i];
    k.position = eyes[i];
    k.orientation = look_at(eyes[i], targets[i]);
    s.keys.push_back(k);
  }
  return s;
}

using path::CameraPath;
using path::OrientationMethod;
using path::PositionMethod;

// The orbit path under each orientation method the plots compare, with the
// same positions (Bézier), so only the rotation differs.
struct OrbitPaths {
  path::PathSpec spec = orbit_spec();
  CameraPath slerp{spec, OrientationMethod::Slerp, PositionMethod::Bezier};
  CameraPath squad{spec, OrientationMethod::Squad, PositionMethod::Bezier};
  CameraPath uniform{spec, OrientationMethod::SquadUniform, PositionMethod::Bezier};
  std::vector<NamedPath> two() const { return {{"slerp", slerp}, {"squad", squad}}; }
  std::vector<NamedPath> three() const {
    return {{"slerp", slerp}, {"squad", squad}, {"squad-uniform", uniform}};
  }
};

// A fresh, empty folder for one test's files under the build tree.
inline std::filesystem::path test_output_dir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(PATHCAST_BINARY_DIR) / "test-output" / "plots" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// 8-bit RGB of pixel (x, y).
inline std::array<int, 3> rgb8_at(const OIIO::ImageBuf& img, int x, int y) {
  float v[3];
  img.getpixel(x, y, v, 3);
  return {static_cast<int>(std::lround(v[0] * 255)), static_cast<int>(std::lround(v[1] * 255)),
          static_cast<int>(std::lround(v[2] * 255))};
}

// The plot module's rasters and OIIO's images, pixel bits unchanged: the
// tests build panels and inspect frames with OIIO.
inline image::Raster to_raster(const OIIO::ImageBuf& img) {
  const OIIO::ImageSpec& s = img.spec();
  const image::PixelType type = s.format == OIIO::TypeDesc::UINT8  ? image::PixelType::UInt8
                                : s.format == OIIO::TypeDesc::HALF ? image::PixelType::Half
                                                                   : image::PixelType::Float;
  image::Raster r(s.width, s.height, s.nchannels, type);
  img.get_pixels(img.roi(), s.format, r.data());
  return r;
}

inline OIIO::ImageBuf to_imagebuf(const image::Raster& r) {
  const OIIO::TypeDesc format = r.type() == image::PixelType::UInt8  ? OIIO::TypeDesc::UINT8
                                : r.type() == image::PixelType::Half ? OIIO::TypeDesc::HALF
                                                                     : OIIO::TypeDesc::FLOAT;
  OIIO::ImageBuf img(OIIO::ImageSpec(r.width(), r.height(), r.channels(), format));
  img.set_pixels(img.roi(), format, r.data());
  return img;
}

}  // namespace pathcast::plot::testing
