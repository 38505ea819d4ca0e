// Fuzz target: camera path text -> io::parse_camera_path (docs/formats.md#camera-path-files) and, for
// every path it accepts, CameraPath evaluation under every orientation x
// position method valid for it (docs/motion.md#lagrange: not on a loop).
//
// Bad text must be rejected with a one-line pathcast::Error. A path the
// loader accepts must build under each method combination and give, at the
// key times, just off them, far outside the range and at frame times:
// finite positions, finite unit quaternions, a finite field of view, finite
// derivatives, and the frames of docs/motion.md#frames-and-time.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_check.h"
#include "fuzz_loader.h"
#include "io/diagnostics.h"
#include "io/path_loader.h"
#include "path/camera_path.h"

namespace {

using namespace pathcast;
using path::CameraPath;

std::string describe(const CameraPath& p, double t) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s/%s at t=%.17g", std::string(to_string(p.orientation_method())).c_str(),
                std::string(to_string(p.position_method())).c_str(), t);
  return buf;
}

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void check_pose(const CameraPath& p, double t) {
  const path::Pose pose = p.pose_at(t);
  const std::string at = describe(p, t);
  PATHCAST_FUZZ_CHECK(finite(pose.position), "non-finite position, " + at);
  const glm::dquat& q = pose.orientation;
  const double norm = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  PATHCAST_FUZZ_CHECK(std::isfinite(norm) && std::abs(norm - 1.0) < 1e-9,
                      "orientation not a unit quaternion, " + at);
  PATHCAST_FUZZ_CHECK(std::isfinite(pose.fov_deg), "non-finite fov, " + at);

  for (path::Side side : {path::Side::Left, path::Side::Right}) {
    const path::Motion m = p.motion_at(t, side);
    PATHCAST_FUZZ_CHECK(finite(m.velocity) && finite(m.acceleration) && finite(m.jerk),
                        "non-finite position derivative, " + at);
    PATHCAST_FUZZ_CHECK(finite(m.omega) && finite(m.alpha) && finite(m.angular_jerk),
                        "non-finite angular derivative, " + at);
    PATHCAST_FUZZ_CHECK(std::isfinite(m.fov_rate), "non-finite fov rate, " + at);
  }
}

// The frames of docs/motion.md#frames-and-time: k = 0 … floor((t_end − t_0)·fps + 1e-9) on an open
// path, t_k < duration on a loop; none missing at the end.
void check_frames(const CameraPath& p) {
  const int n = p.frame_count();
  PATHCAST_FUZZ_CHECK(n >= 1 && n <= io::kMaxFrames, "frame count " + std::to_string(n));
  PATHCAST_FUZZ_CHECK(p.frame_time(0) == p.start_time(), "frame 0 is not at the first key");
  const double t0 = p.start_time(), t1 = p.end_time();
  // Rounding of t_0 + k/fps, plus the 1e-9 frame tolerance of docs/motion.md#frames-and-time.
  const double slack =
      1e-9 / p.fps() + 8 * std::numeric_limits<double>::epsilon() * (std::abs(t0) + std::abs(t1));
  const double last = p.frame_time(n - 1), next = p.frame_time(n);
  if (p.is_loop()) {
    PATHCAST_FUZZ_CHECK(last < t1, "a loop repeats its seam frame: last frame at " + std::to_string(last));
  } else {
    PATHCAST_FUZZ_CHECK(last <= t1 + slack, "a frame after the end of the path");
  }
  PATHCAST_FUZZ_CHECK(next >= t1 - slack, "frames missing before the end of the path");

  // Every frame up to 64, then a sparse stride: bounded work per input.
  const int stride = n <= 64 ? 1 : n / 32;
  double previous = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; k += stride) {
    const double t = p.frame_time(k);
    PATHCAST_FUZZ_CHECK(std::isfinite(t) && t >= previous,
                        "frame times not increasing at frame " + std::to_string(k));
    previous = t;
    check_pose(p, t);
  }
  check_pose(p, last);
}

void check_path(const CameraPath& p) {
  const double inf = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= p.segment_count(); ++i) {
    const double t = p.key_time(i);
    for (double u : {t, std::nextafter(t, -inf), std::nextafter(t, inf), t - 1e-6, t + 1e-6})
      check_pose(p, u);
    if (i < p.segment_count()) {
      const double t_next = p.key_time(i + 1);
      check_pose(p, t + (t_next - t) / 3);
      check_pose(p, t + (t_next - t) / 2);
    }
  }
  for (double u : {p.start_time() - 1.0, p.end_time() + 1.0, -1e300, 1e300, -inf, inf,
                   std::numeric_limits<double>::quiet_NaN()})
    check_pose(p, u);
  check_frames(p);
}

// What the loader promises about every path it accepts (docs/formats.md#camera-path-files,
// path_loader.h). The field of view between keys is not checked: bezier and
// lagrange overshoot the keys' values (170° then 169° nine seconds later
// reaches 361°); that is for the path maths to decide, not the loader.
void check_spec(const path::PathSpec& s) {
  PATHCAST_FUZZ_CHECK(s.keys.size() >= 2, "a path of fewer than 2 keys");
  PATHCAST_FUZZ_CHECK(s.fps > 0 && std::isfinite(s.fps), "fps not positive and finite");
  for (std::size_t i = 0; i < s.keys.size(); ++i) {
    const path::Keyframe& k = s.keys[i];
    const std::string at = "keys[" + std::to_string(i) + "]";
    PATHCAST_FUZZ_CHECK(std::abs(k.t) <= io::kMaxCoordinate, at + ": time out of range");
    PATHCAST_FUZZ_CHECK(i == 0 || k.t > s.keys[i - 1].t, at + ": time not after the previous key's");
    for (int c = 0; c < 3; ++c)
      PATHCAST_FUZZ_CHECK(std::abs(k.position[c]) <= io::kMaxCoordinate, at + ": position");
    PATHCAST_FUZZ_CHECK(k.fov_deg > 0 && k.fov_deg < 180, at + ": fov out of (0, 180)");
    const double norm = glm::length(k.orientation);
    PATHCAST_FUZZ_CHECK(std::abs(norm - 1.0) < 1e-12, at + ": orientation not normalised");
    for (const auto& h : {k.handles.in, k.handles.out})
      if (h)
        for (int c = 0; c < 3; ++c)
          PATHCAST_FUZZ_CHECK(std::abs((*h)[c]) <= io::kMaxCoordinate, at + ": handle");
  }
  PATHCAST_FUZZ_CHECK(!s.keys.front().handles.in || s.loop, "'in' on the first key of an open path");
  PATHCAST_FUZZ_CHECK(!s.keys.back().handles.out || s.loop, "'out' on the last key of an open path");
  if (s.loop) PATHCAST_FUZZ_CHECK(s.duration > s.keys.back().t, "a loop ending before its last key");
}

bool same_keys(const path::PathSpec& a, const path::PathSpec& b) {
  if (a.keys.size() != b.keys.size() || a.fps != b.fps || a.loop != b.loop || a.duration != b.duration ||
      a.orientation != b.orientation || a.position != b.position)
    return false;
  for (std::size_t i = 0; i < a.keys.size(); ++i) {
    const path::Keyframe &p = a.keys[i], &q = b.keys[i];
    if (p.t != q.t || p.position != q.position || p.orientation != q.orientation || p.fov_deg != q.fov_deg ||
        p.handles.in != q.handles.in || p.handles.out != q.handles.out)
      return false;
  }
  return true;
}

void evaluate(const path::PathSpec& spec) {
  using path::OrientationMethod;
  using path::PositionMethod;
  for (OrientationMethod o :
       {OrientationMethod::Slerp, OrientationMethod::Squad, OrientationMethod::SquadUniform})
    for (PositionMethod m : {PositionMethod::Linear, PositionMethod::Bezier, PositionMethod::Lagrange}) {
      if (spec.loop && !path::supports_loop(m)) continue;  // an error by docs/motion.md#lagrange
      try {
        check_path(CameraPath(spec, o, m));
      } catch (const std::exception& e) {
        pathcast::fuzz::finding(std::string("a path the loader accepted fails in CameraPath (") +
                                std::string(to_string(o)) + "/" + std::string(to_string(m)) +
                                "): " + e.what());
      }
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  io::Diagnostics diagnostics;
  const auto loaded = pathcast::fuzz::load(
      "parse_camera_path", text, [&] { return io::parse_camera_path(text, "fuzz.yaml", diagnostics); });
  pathcast::fuzz::check_warnings(diagnostics, true);
  if (!loaded) return 0;
  const path::PathSpec& spec = *loaded;
  check_spec(spec);
  // The same text reads the same way twice (no hidden state in the loader).
  io::Diagnostics again;
  const path::PathSpec second = io::parse_camera_path(text, "fuzz.yaml", again);
  PATHCAST_FUZZ_CHECK(same_keys(spec, second) && again.warnings().size() == diagnostics.warnings().size(),
                      "the same text read twice gave two paths");
  evaluate(spec);
  return 0;
}
