#include "interop/nerfstudio_import.h"

#include <algorithm>
#include <cmath>
#include <glm/mat3x3.hpp>

#include "base/error.h"
#include "interop/import_checks.h"
#include "path/rotation_forms.h"

namespace pathcast::interop {

namespace {

struct Pose {
  glm::dvec3 position;
  glm::dquat orientation;
  double deviation;  // Frobenius distance of the matrix's 3×3 from its rotation
};

// A camera-to-world matrix: 16 numbers row-major (the viewer writes
// `pose.as_matrix().flatten()`), or 4 rows of 4. The legacy web viewer wrote
// `matrix` as a string holding three.js's column-major `elements`.
Pose read_matrix(const JsonRef& ref, const glm::dquat& to_world) {
  std::vector<double> m;
  bool column_major = false;
  nlohmann::json parsed;
  std::optional<JsonRef> legacy;
  if (ref.json().is_string()) {
    try {
      parsed = nlohmann::json::parse(ref.string());
    } catch (const std::exception&) {  // nlohmann: a syntax error, or a number beyond a double
      ref.fail_expected("a 4x4 matrix (16 numbers)");
    }
    legacy.emplace(parsed, ref.file());
    column_major = true;
  }
  const JsonRef& src = legacy ? *legacy : ref;
  if (src.is_array() && src.json().size() == 4 && src.json()[0].is_array()) {
    for (const JsonRef& row : src.items())
      for (double v : row.numbers(4)) m.push_back(v);
  } else if (src.is_array() && src.json().size() == 16) {
    m = src.numbers(16);
  } else {
    ref.fail_expected("a camera-to-world 4x4 matrix (16 numbers, row-major)");
  }
  auto at = [&](int r, int c) { return column_major ? m[c * 4 + r] : m[r * 4 + c]; };
  glm::dmat3 rot;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rot[c][r] = at(r, c);  // glm is column-major
  const auto fit = closest_rotation(rot);
  if (!fit) ref.fail("the matrix's 3x3 part is singular or mirrored: expected a camera-to-world rotation");
  double dev = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) dev += (rot[c][r] - (*fit)[c][r]) * (rot[c][r] - (*fit)[c][r]);
  const glm::dvec3 t(at(0, 3), at(1, 3), at(2, 3));
  return {glm::mat3_cast(to_world) * t, to_world * path::quat_from_matrix(*fit), std::sqrt(dev)};
}

double read_fov(const JsonRef& ref) {
  return ref.number([](double v) { return v > 0.0 && v < 180.0; },
                    "a vertical field of view in degrees, 0 < fov < 180");
}

double positive(const JsonRef& ref, std::string_view what) {
  return ref.number([](double v) { return v > 0.0 && v <= kMaxTime; }, what);
}

// What reading the poses gives besides the keys: their orientations (signs
// not yet canonical), how far the matrices were from rotations, and the
// header lines that say where the keys came from.
struct ReadPoses {
  std::vector<glm::dquat> qs;
  double max_dev = 0.0;
  std::size_t off = 0;  // matrices not orthonormal to 1e-9
  std::vector<std::string> notes;
};

// An entry's fov, or the file's default_fov.
struct FovOf {
  bool has_default = false;
  double fallback = 0.0;
  double operator()(const JsonRef& entry) const {
    if (auto f = entry.find("fov")) return read_fov(*f);
    if (has_default) return fallback;
    entry.fail("missing 'fov' (and no 'default_fov' at the top)");
  }
};

// A key at time t with pose p; its orientation waits in r.qs for the signs
// to be made canonical over all keys.
void add_key(double t, const Pose& p, double fov_deg, ReadPoses& r, path::PathSpec& spec) {
  path::Keyframe key;
  key.t = t;
  key.position = p.position;
  key.fov_deg = fov_deg;
  r.qs.push_back(p.orientation);
  spec.keys.push_back(key);
  r.max_dev = std::max(r.max_dev, p.deviation);
  r.off += p.deviation > 1e-9;
}

// The dense 'camera_path': one key per rendered frame.
ReadPoses read_dense(const JsonRef& root, const JsonRef& dense, const ImportOptions& options,
                     const glm::dquat& to_world, const FovOf& fov_of, bool cycle, path::PathSpec& spec) {
  ReadPoses r;
  const auto frames = dense.items();
  double file_fps = 0.0;
  if (auto f = root.find("fps"))
    file_fps = positive(*f, "a number of frames per second > 0");
  else if (auto s = root.find("seconds"))
    file_fps = frames.size() / positive(*s, "a duration in seconds > 0");
  else
    root.fail("missing 'fps' (or 'seconds'): the times of the camera_path frames are k/fps");
  // pathcast's own export records where its time axis started.
  double start = 0.0;
  if (auto pc = root.find("pathcast"); pc && pc->is_object() && pc->has("start_time"))
    start =
        pc->get("start_time").number([](double v) { return std::abs(v) <= kMaxTime; }, "a time in seconds");
  for (std::size_t k = 0; k < frames.size(); ++k) {
    // The matrix before the fov: an entry wrong in both is reported by its matrix.
    const Pose p = read_matrix(frames[k].get("camera_to_world"), to_world);
    add_key(start + static_cast<double>(k) / file_fps, p, fov_of(frames[k]), r, spec);
  }
  spec.fps = options.fps.value_or(file_fps);
  // ns-render shows frame i at i/N of a cycle: the seam frame is not repeated,
  // exactly pathcast's loop (docs/formats.md#loops).
  spec.loop = cycle && frames.size() >= 2;
  if (spec.loop) spec.duration = start + static_cast<double>(frames.size()) / file_fps;
  r.notes.push_back("Source: the dense 'camera_path' (" + std::to_string(frames.size()) +
                    " frames, what ns-render renders), frame k at t = " +
                    (start != 0.0 ? shortest(start) + " + " : std::string()) + "k/" + shortest(file_fps) +
                    " s" + (spec.loop ? "; is_cycle: a loop of " + shortest(spec.duration) + " s." : "."));
  r.notes.push_back("Methods squad + bezier: a smooth curve through every rendered frame; sampled at " +
                    shortest(file_fps) + " fps it");
  r.notes.push_back("gives exactly those frames. (--keyframes imports the editable keyframes instead.)");
  return r;
}

// The editable 'keyframes', timed by their transitions (or spread over 'seconds').
ReadPoses read_keyframes(const JsonRef& root, const JsonRef& keyframes, const ImportOptions& options,
                         const glm::dquat& to_world, const FovOf& fov_of, bool cycle, path::PathSpec& spec) {
  ReadPoses r;
  const auto keys = keyframes.items();
  // Times: nerfstudio's transition durations (default_transition_sec, a
  // key's override_transition_sec for the transition into it); older files
  // spread the keys evenly over `seconds`.
  const bool transitions = root.has("default_transition_sec") ||
                           std::any_of(keys.begin(), keys.end(),
                                       [](const JsonRef& k) { return k.has("override_transition_sec"); });
  double default_transition = 0.0;
  if (auto d = root.find("default_transition_sec"))
    default_transition = positive(*d, "a duration in seconds > 0");
  auto transition_into = [&](const JsonRef& k) {
    const bool enabled =
        k.find("override_transition_enabled") && k.get("override_transition_enabled").boolean();
    if (enabled && k.has("override_transition_sec") && !k.get("override_transition_sec").json().is_null())
      return positive(k.get("override_transition_sec"), "a duration in seconds > 0");
    if (default_transition > 0.0) return default_transition;
    k.fail("no transition time: expected 'default_transition_sec' at the top or an enabled override");
  };
  double seconds = 0.0;
  if (!transitions) {
    seconds = positive(root.get("seconds"), "a duration in seconds > 0");
    if (keys.size() < 2 && !cycle) keyframes.fail("expected at least 2 keyframes");
  }
  double t = 0.0;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (transitions && i > 0) t += transition_into(keys[i]);
    if (!transitions) t = i * seconds / static_cast<double>(cycle ? keys.size() : keys.size() - 1);
    const Pose p = read_matrix(keys[i].get("matrix"), to_world);
    add_key(t, p, fov_of(keys[i]), r, spec);
  }
  spec.loop = cycle;
  if (cycle) spec.duration = transitions ? t + transition_into(keys[0]) : seconds;
  double file_fps = 30.0;
  if (auto f = root.find("fps")) file_fps = positive(*f, "a number of frames per second > 0");
  spec.fps = options.fps.value_or(file_fps);
  r.notes.push_back("Source: the " + std::to_string(keys.size()) + " 'keyframes' (" +
                    (transitions ? std::string("times from the transition durations")
                                 : "evenly spread over 'seconds' = " + shortest(seconds)) +
                    (cycle ? "; is_cycle: a loop)." : ")."));
  r.notes.push_back(
      "nerfstudio interpolates them with Kochanek-Bartels splines (tension = smoothness_value); "
      "the closest pathcast");
  r.notes.push_back(
      "methods are squad + bezier (Catmull-Rom-like, tension 0): equal at every key, close between.");
  return r;
}

}  // namespace

bool is_nerfstudio_camera_path(const nlohmann::json& json) {
  return json.is_object() && (json.contains("camera_path") || json.contains("keyframes"));
}

ImportedPath import_nerfstudio(const JsonRef& root, const ImportOptions& options) {
  if (!root.is_object())
    root.fail_expected("a nerfstudio camera path (an object with 'camera_path' or 'keyframes')");
  const glm::dquat to_world = world_from_source(options.up);
  const bool has_default_fov = root.has("default_fov");
  const double default_fov = has_default_fov ? read_fov(root.get("default_fov")) : 0.0;
  const bool cycle = root.find("is_cycle") && root.get("is_cycle").boolean();
  const FovOf fov_of{has_default_fov, default_fov};
  const auto dense = root.find("camera_path");
  const auto keyframes = root.find("keyframes");
  const bool use_dense = dense && dense->size() > 0 && !options.nerfstudio_keyframes;
  if (!use_dense && !(keyframes && keyframes->size() > 0)) {
    if (options.nerfstudio_keyframes) root.fail("--keyframes: the file has no 'keyframes'");
    root.fail("expected a non-empty 'camera_path' or 'keyframes' list");
  }

  ImportedPath out;
  path::PathSpec& spec = out.spec;
  const ReadPoses r = use_dense ? read_dense(root, *dense, options, to_world, fov_of, cycle, spec)
                                : read_keyframes(root, *keyframes, options, to_world, fov_of, cycle, spec);
  std::vector<glm::dquat> qs = r.qs;
  spec.orientation = path::OrientationMethod::Squad;
  spec.position = path::PositionMethod::Bezier;
  canonicalise_signs(qs);
  for (std::size_t i = 0; i < qs.size(); ++i) spec.keys[i].orientation = qs[i];
  check_importable(spec, root.file());
  if (spec.loop && !(spec.duration > spec.keys.back().t))
    root.fail("the loop's closing transition has no duration");

  auto& n = out.notes;
  n.push_back("Imported by `pathcast import` from " + root.file() + " (nerfstudio camera path).");
  for (const std::string& s : r.notes) n.push_back(s);
  n.push_back("");
  n.push_back(
      "Conventions: nerfstudio's matrices are camera-to-world with the camera looking down -Z, +Y up");
  n.push_back(
      "(OpenGL), as pathcast's (docs/motion.md#conventions). " +
      std::string(
          options.up == UpAxis::Z
              ? "The source world is Z-up (--up z): rotated -90 degrees about X into pathcast's +Y up."
              : "The world is taken as +Y up (--up y; nerfstudio scenes are often Z-up: use --up z)."));
  n.push_back(
      "Rotations: the closest rotation to each matrix's 3x3 part (polar decomposition, not Gram-Schmidt,");
  n.push_back(
      "so no axis is favoured); " +
      (r.off ? std::to_string(r.off) + " matrices were not orthonormal, the largest deviation " +
                   shortest(r.max_dev)
             : std::string("every matrix was orthonormal to 1e-9")) +
      "; quaternion signs canonicalised (docs/motion.md#quaternion-basics). fov is vertical, in degrees.");
  return out;
}

}  // namespace pathcast::interop
