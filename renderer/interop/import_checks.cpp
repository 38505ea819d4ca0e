#include "interop/import_checks.h"

#include <cmath>

#include "base/error.h"
#include "interop/path_writer.h"
#include "io/path_loader.h"

namespace pathcast::interop {

namespace {

bool in_range(const glm::dvec3& v) {
  return std::abs(v.x) <= io::kMaxCoordinate && std::abs(v.y) <= io::kMaxCoordinate &&
         std::abs(v.z) <= io::kMaxCoordinate;
}

}  // namespace

void check_importable(const path::PathSpec& spec, const std::string& file) {
  auto fail = [&](std::size_t i, const std::string& what) {
    throw Error(ExitCode::DataError, SourceMark{file, 0, 0},
                "key " + std::to_string(i) + " (t = " + shortest(spec.keys[i].t) + " s): " + what);
  };
  if (spec.keys.size() < 2)
    throw Error(ExitCode::DataError, SourceMark{file, 0, 0},
                "fewer than 2 keys: a camera path needs at least 2");
  for (std::size_t i = 0; i < spec.keys.size(); ++i) {
    const path::Keyframe& k = spec.keys[i];
    if (!(std::abs(k.t) <= kMaxTime)) fail(i, "a time beyond 1e9 s");
    if (i > 0 && !(k.t > spec.keys[i - 1].t)) fail(i, "times must increase strictly");
    if (!in_range(k.position)) fail(i, "a position coordinate beyond 1e9 (pathcast's limit)");
    if ((k.handles.in && !in_range(*k.handles.in)) || (k.handles.out && !in_range(*k.handles.out)))
      fail(i, "a Bézier handle beyond 1e9 (pathcast's limit)");
    if (!(k.fov_deg > 0.0 && k.fov_deg < 180.0))
      fail(i, "field of view " + shortest(k.fov_deg) + " degrees: expected 0 < fov < 180");
  }
  const double span = (spec.loop ? spec.duration : spec.keys.back().t) - spec.keys.front().t;
  if (span * spec.fps + 1.0 > io::kMaxFrames)
    throw Error(ExitCode::DataError, SourceMark{file, 0, 0},
                shortest(spec.fps) + " frames per second over " + shortest(span) + " s is more than " +
                    shortest(io::kMaxFrames) + " frames");
}

}  // namespace pathcast::interop
