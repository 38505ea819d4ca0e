#include "interop/path_writer.h"

#include <charconv>
#include <cmath>

namespace pathcast::interop {

std::string shortest(double v) {
  if (v == 0.0) return "0";  // also −0: a file should not show "-0"
  char buf[32];
  const bool whole = std::abs(v) < 1e15 && v == std::trunc(v);
  const auto r = whole ? std::to_chars(buf, buf + sizeof buf, static_cast<long long>(v))
                       : std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

namespace {

std::string vec3(const glm::dvec3& v) {
  return "[" + shortest(v.x) + ", " + shortest(v.y) + ", " + shortest(v.z) + "]";
}

}  // namespace

std::string write_path_yaml(const ImportedPath& in) {
  const path::PathSpec& s = in.spec;
  std::string out;
  for (const std::string& note : in.notes) out += note.empty() ? "#\n" : "# " + note + "\n";
  out += "camera-path: 1\n";
  out += "fps: " + shortest(s.fps) + "\n";
  if (s.loop) out += "loop: true\nduration: " + shortest(s.duration) + "\n";
  out += "interpolation:\n";
  out += "  orientation: " + std::string(path::to_string(s.orientation)) + "\n";
  out += "  position: " + std::string(path::to_string(s.position)) + "\n";
  out += "keys:\n";
  for (const path::Keyframe& k : s.keys) {
    const glm::dquat& q = k.orientation;
    out += "  - t: " + shortest(k.t) + "\n";
    out += "    position: " + vec3(k.position) + "\n";
    out += "    quat_wxyz: [" + shortest(q.w) + ", " + shortest(q.x) + ", " + shortest(q.y) + ", " +
           shortest(q.z) + "]\n";
    out += "    fov_deg: " + shortest(k.fov_deg) + "\n";
    if (in.handles && (k.handles.in || k.handles.out)) {
      out += "    handles: {";
      if (k.handles.in) out += "in: " + vec3(*k.handles.in);
      if (k.handles.in && k.handles.out) out += ", ";
      if (k.handles.out) out += "out: " + vec3(*k.handles.out);
      out += "}\n";
    }
  }
  return out;
}

}  // namespace pathcast::interop
