// pathcast sample PATH: the interpolated camera pose at frame times (or at
// given times) as CSV or JSON (docs/cli.md) — for plotting a path, checking it
// before a long render, or comparing interpolation methods.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/method_list.h"
#include "base/error.h"
#include "base/format.h"
#include "io/diagnostics.h"
#include "io/path_loader.h"
#include "io/yaml_suggest.h"
#include "path/camera_path.h"

namespace pathcast::app {

namespace {

struct SampleOptions {
  std::string path;
  double fps = 0.0;
  std::string times;
  std::string orientation, position;
  std::string format = "csv";
  CLI::Option* fps_option = nullptr;
  CLI::Option* times_option = nullptr;
};

constexpr const char* kCsvHeader = "frame,t,px,py,pz,qw,qx,qy,qz,fov_deg,speed,angular_speed";

// "0, 0.5,2" → {0, 0.5, 2}; every entry a finite number.
std::vector<double> parse_times(const std::string& text) {
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto first = item.find_first_not_of(" \t"), last = item.find_last_not_of(" \t");
    item = first == std::string::npos ? std::string() : item.substr(first, last - first + 1);
    const char* b = item.data() + (!item.empty() && item[0] == '+' ? 1 : 0);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(b, item.data() + item.size(), v);
    if (item.empty() || ec != std::errc() || end != item.data() + item.size() || !std::isfinite(v))
      throw_usage_error(
          "--times: expected a comma-separated list of finite times in seconds (e.g. 0,0.5,2), found '" +
          item + "' in '" + text + "'");
    out.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

template <class Method>
Method parse_method(const std::string& option, const std::string& name,
                    std::optional<Method> (*parse)(std::string_view),
                    std::initializer_list<std::string_view> names, std::string_view reserved) {
  if (auto m = parse(name)) return *m;
  const std::vector<std::string_view> list(names);
  if (name == reserved)
    throw_usage_error(option + ": '" + name +
                      "' is not available yet in this version of pathcast; expected one of " +
                      io::join_names(list));
  std::string message = option + ": expected one of " + io::join_names(list) + ", found '" + name + "'";
  if (auto near = io::nearest_name(name, list)) message += " (did you mean '" + std::string(*near) + "'?)";
  throw_usage_error(message);
}

struct Sample {
  int frame;
  double t;
  path::Pose pose;
  double speed, angular_speed;
};

Sample sample_at(const path::CameraPath& camera, int frame, double t) {
  Sample s{frame, t, camera.pose_at(t), 0.0, 0.0};
  // Outside its time range the pose is held (docs/motion.md#interpolation): it does not move.
  if (t < camera.start_time() || t > camera.end_time()) return s;
  // docs/motion.md#interpolation: at a key the right-hand limit, at the end time the left-hand one.
  const path::Side side = t >= camera.end_time() ? path::Side::Left : path::Side::Right;
  const path::Motion m = camera.motion_at(t, side);
  s.speed = glm::length(m.velocity);
  s.angular_speed = glm::length(m.omega);
  return s;
}

void print_csv_row(const Sample& s) {
  const auto& p = s.pose.position;
  const auto& q = s.pose.orientation;
  std::printf("%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", s.frame, s.t, p.x,
              p.y, p.z, q.w, q.x, q.y, q.z, s.pose.fov_deg, s.speed, s.angular_speed);
}

std::string json_row(const Sample& s) {
  const auto& p = s.pose.position;
  const auto& q = s.pose.orientation;
  nlohmann::ordered_json j;
  j["frame"] = s.frame;
  j["t"] = s.t;
  j["position"] = {p.x, p.y, p.z};
  j["orientation"] = {q.w, q.x, q.y, q.z};
  j["fov_deg"] = s.pose.fov_deg;
  j["speed"] = s.speed;
  j["angular_speed"] = s.angular_speed;
  return j.dump();
}

int run_sample(const SampleOptions& o) {
  const bool fps_given = o.fps_option->count() > 0;
  const bool times_given = o.times_option->count() > 0;
  if (fps_given && !(std::isfinite(o.fps) && o.fps > 0.0))
    throw_usage_error("--fps: expected a number of samples per second > 0, found " + shortest(o.fps));
  std::vector<double> times;
  if (times_given) times = parse_times(o.times);

  // Every flag is checked before the file is read: a usage error is 64
  // whatever the file holds.
  std::optional<path::OrientationMethod> orientation_flag;
  if (!o.orientation.empty())
    orientation_flag =
        parse_method<path::OrientationMethod>("--orientation", o.orientation, path::parse_orientation_method,
                                              {"slerp", "squad", "squad-uniform", "c2-spline"}, "");
  std::optional<path::PositionMethod> position_flag;
  if (!o.position.empty())
    position_flag = parse_method<path::PositionMethod>("--position", o.position, path::parse_position_method,
                                                       {"linear", "bezier", "lagrange"}, "");

  io::Diagnostics diagnostics;
  path::PathSpec spec = io::load_camera_path(o.path, diagnostics);
  diagnostics.print(stderr);
  const path::OrientationMethod orientation = orientation_flag.value_or(spec.orientation);
  const path::PositionMethod position = position_flag.value_or(spec.position);
  check_position_on_loop(position, spec.loop, o.path);
  // The file's own methods were warned about by the loader; these are the
  // same warnings for methods chosen on the command line (docs/formats.md#camera-path-files).
  const bool has_handles = std::any_of(spec.keys.begin(), spec.keys.end(),
                                       [](const path::Keyframe& k) { return k.handles.in || k.handles.out; });
  if (position_flag && position != path::PositionMethod::Bezier &&
      spec.position == path::PositionMethod::Bezier && has_handles)
    std::fprintf(stderr, "pathcast: warning: --position %s ignores the Bézier handles in %s\n",
                 std::string(path::to_string(position)).c_str(), o.path.c_str());
  if (position != spec.position && position == path::PositionMethod::Lagrange && spec.keys.size() > 10)
    std::fprintf(
        stderr,
        "pathcast: warning: --position lagrange through %zu keys swings between keys (Runge's phenomenon)\n",
        spec.keys.size());

  // --fps changes only the sampling rate; frame: keys were already converted
  // with the file's fps (docs/cli.md).
  if (fps_given) {
    const double span = (spec.loop ? spec.duration : spec.keys.back().t) - spec.keys.front().t;
    if (span * o.fps + 1.0 > io::kMaxFrames)
      throw_usage_error("--fps " + shortest(o.fps) + " over " + shortest(span) + " s gives more than " +
                        shortest(io::kMaxFrames) + " samples");
    spec.fps = o.fps;
  }
  const path::CameraPath camera(spec, orientation, position);

  std::vector<std::pair<int, double>> at;  // (frame, t)
  if (times_given) {
    for (std::size_t i = 0; i < times.size(); ++i) at.emplace_back(static_cast<int>(i), times[i]);
  } else {
    for (int k = 0; k < camera.frame_count(); ++k) at.emplace_back(k, camera.frame_time(k));
  }

  if (o.format == "json") {
    nlohmann::ordered_json head;
    head["path"] = o.path;
    head["methods"] = {{"orientation", std::string(path::to_string(orientation))},
                       {"position", std::string(path::to_string(position))}};
    if (times_given)
      head["fps"] = nullptr;
    else
      head["fps"] = spec.fps;
    std::string text = head.dump();
    text.pop_back();  // reopen the object to stream the samples into it
    std::fputs(text.c_str(), stdout);
    std::fputs(",\"samples\":[", stdout);
    for (std::size_t i = 0; i < at.size(); ++i) {
      std::fputs(i ? ",\n" : "\n", stdout);
      std::fputs(json_row(sample_at(camera, at[i].first, at[i].second)).c_str(), stdout);
    }
    std::fputs("\n]}\n", stdout);
  } else {
    std::puts(kCsvHeader);
    for (const auto& [frame, t] : at) print_csv_row(sample_at(camera, frame, t));
  }
  if (std::fflush(stdout) != 0 || std::ferror(stdout))
    throw Error(ExitCode::CantCreate,
                std::string("cannot write the samples to standard output: ") + std::strerror(errno));
  return 0;
}

void define_sample(CLI::App* sub, SampleOptions& o) {
  add_path_argument(*sub, o.path, "camera path file (YAML; see paths/*.yaml for examples)");
  o.fps_option = sub->add_option("--fps", o.fps,
                                 "samples per second (default: the file's fps), starting at the first key");
  o.times_option =
      sub->add_option("--times", o.times, "sample exactly at these times in seconds, e.g. 0,0.5,2");
  o.fps_option->excludes(o.times_option);
  o.times_option->excludes(o.fps_option);
  sub->add_option(
      "--orientation", o.orientation,
      "orientation interpolation: slerp, squad, squad-uniform or c2-spline (default: the file's)");
  sub->add_option("--position", o.position,
                  "position interpolation: linear, bezier or lagrange (default: the file's)");
  sub->add_option("--format", o.format, "output format: csv (default) or json")
      ->check(CLI::IsMember({"csv", "json"}));
  sub->footer(
      "Columns: frame (0-based frame number; with --times the index of the time), t (seconds),\n"
      "px py pz (camera position), qw qx qy qz (unit quaternion, camera -> world; the camera looks\n"
      "down its -Z), fov_deg (vertical field of view), speed (scene units/s), angular_speed (rad/s).\n"
      "Numbers are printed in full double precision. At a key, speeds are the right-hand limit\n"
      "(the left-hand one at the end); before the first key and after the end the pose is held\n"
      "and the speeds are 0.\n"
      "\n"
      "Examples:\n"
      "  pathcast sample paths/orbit.yaml                   every frame at the file's fps\n"
      "  pathcast sample paths/orbit.yaml --fps 4           four samples per second\n"
      "  pathcast sample paths/orbit.yaml --times 0,2.5,8   exactly these times\n"
      "  pathcast sample paths/flythrough.yaml --orientation slerp --format json\n"
      "\n"
      "Exit status: 0 ok, 64 bad command line, 65 bad path file, 66 path file missing.\n");
}

}  // namespace

const DefineCommand kDefineSample = define_command<SampleOptions, define_sample, run_sample>;

}  // namespace pathcast::app
