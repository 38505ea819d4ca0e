// `pathcast retime PATH -o OUT.yaml [--max-angular-speed DEG_S]
// [--max-angular-accel DEG_S2] [--max-speed U_S] [--max-accel U_S2]
// [--comfort]` (docs/check.md#retime): the same keys at new times, the
// shortest that keep every given limit on the continuous curve
// (path/speed_limits.h). Prints the before/after peaks.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>

#include "app/commands.h"
#include "base/error.h"
#include "interop/path_writer.h"
#include "io/diagnostics.h"
#include "io/path_loader.h"
#include "output/atomic_file.h"
#include "path/camera_path.h"
#include "path/speed_limits.h"

namespace pathcast::app {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// RED's panning rule of thumb (docs/check.md#comfort): no faster than one
// image width in seven seconds.
constexpr double kComfortSecondsPerWidth = 7.0;
constexpr double kComfortAspect = 16.0 / 9.0;

struct RetimeOptions {
  std::string path, output;
  double angular_speed = 0, angular_accel = 0, speed = 0, accel = 0;
  bool comfort = false;
  CLI::Option *angular_speed_opt = nullptr, *angular_accel_opt = nullptr, *speed_opt = nullptr,
              *accel_opt = nullptr;
};

std::optional<double> limit(CLI::Option* opt, double value, const std::string& name, const char* unit,
                            double to_si) {
  if (opt->count() == 0) return std::nullopt;
  if (!(value > 0.0 && std::isfinite(value)))
    throw_usage_error(name + ": expected a positive limit in " + unit + ", found " +
                      fmt::format("{:g}", value) + " (no path can keep a zero limit and still move)");
  return value * to_si;
}

// The comfortable pan rate for the narrowest view of the path: one 16:9
// image width (from the vertical fov) per seven seconds.
double comfort_angular_speed(const path::PathSpec& spec) {
  double fov = 180.0;
  for (const auto& k : spec.keys) fov = std::min(fov, k.fov_deg);
  const double horizontal = 2.0 * std::atan(kComfortAspect * std::tan(0.5 * fov * kDeg));
  return horizontal / kComfortSecondsPerWidth;
}

void print_row(const char* label, const char* unit, double before, double after, std::optional<double> lim,
               double from_si) {
  const std::string l = lim ? fmt::format("{:.4g}", *lim * from_si) : "-";
  std::printf("  %-22s %-8s %12.4g %12.4g %10s\n", label, unit, before * from_si, after * from_si, l.c_str());
}

int run_retime(const RetimeOptions& o) {
  path::MotionLimits limits;
  limits.angular_speed = limit(o.angular_speed_opt, o.angular_speed, "--max-angular-speed", "deg/s", kDeg);
  limits.angular_accel = limit(o.angular_accel_opt, o.angular_accel, "--max-angular-accel", "deg/s^2", kDeg);
  limits.speed = limit(o.speed_opt, o.speed, "--max-speed", "units/s", 1.0);
  limits.accel = limit(o.accel_opt, o.accel, "--max-accel", "units/s^2", 1.0);
  if (!limits.any() && !o.comfort)
    throw_usage_error(
        "give at least one limit: --max-angular-speed, --max-angular-accel, --max-speed, --max-accel or "
        "--comfort");

  io::Diagnostics diagnostics;
  path::PathSpec spec = io::load_camera_path(o.path, diagnostics);
  diagnostics.print(stderr);
  if (spec.timing != path::Timing::Keys)
    throw_usage_error(o.path +
                      " uses 'timing: constant-speed', which chooses its own times; retime works on "
                      "'timing: keys' paths");
  if (o.comfort && !limits.angular_speed) limits.angular_speed = comfort_angular_speed(spec);

  const path::CameraPath before(spec);
  const path::RetimeResult result = path::retime_to_limits(spec, limits);
  const path::CameraPath after(result.spec);
  const path::MotionPeaks pb = path::motion_peaks(before), pa = path::motion_peaks(after);

  interop::ImportedPath out;
  out.spec = result.spec;
  for (const auto& k : spec.keys) out.handles |= k.handles.in.has_value() || k.handles.out.has_value();
  out.notes = {fmt::format("Re-timed by `pathcast retime` from {}: the same keys at new times,", o.path),
               "the shortest found that keep these limits on the continuous curve:"};
  if (limits.angular_speed)
    out.notes.push_back(fmt::format("  angular speed <= {:.6g} deg/s", *limits.angular_speed / kDeg));
  if (limits.angular_accel)
    out.notes.push_back(
        fmt::format("  angular acceleration <= {:.6g} deg/s^2", *limits.angular_accel / kDeg));
  if (limits.speed) out.notes.push_back(fmt::format("  speed <= {:.6g} units/s", *limits.speed));
  if (limits.accel) out.notes.push_back(fmt::format("  acceleration <= {:.6g} units/s^2", *limits.accel));
  out.notes.push_back(fmt::format("Duration {:.6g} s (was {:.6g} s).", after.end_time() - after.start_time(),
                                  before.end_time() - before.start_time()));
  const std::string text = interop::write_path_yaml(out);
  output::write_file_atomically(o.output, {reinterpret_cast<const unsigned char*>(text.data()), text.size()});

  std::printf("%s -> %s\n", o.path.c_str(), o.output.c_str());
  std::printf("  %-22s %-8s %12s %12s %10s\n", "", "", "before", "after", "limit");
  print_row("duration", "s", before.end_time() - before.start_time(), after.end_time() - after.start_time(),
            std::nullopt, 1.0);
  print_row("peak angular speed", "deg/s", pb.angular_speed, pa.angular_speed, limits.angular_speed,
            1.0 / kDeg);
  print_row("peak angular accel", "deg/s^2", pb.angular_accel, pa.angular_accel, limits.angular_accel,
            1.0 / kDeg);
  print_row("peak speed", "units/s", pb.speed, pa.speed, limits.speed, 1.0);
  print_row("peak accel", "units/s^2", pb.accel, pa.accel, limits.accel, 1.0);
  return std::fflush(stdout) == 0 ? 0 : static_cast<int>(ExitCode::CantCreate);
}

void define_retime(CLI::App* sub, RetimeOptions& o) {
  add_path_argument(*sub, o.path, "camera path file (YAML; timing: keys)");
  sub->add_option("-o,--output", o.output, "the re-timed path file to write (YAML)")->required();
  o.angular_speed_opt =
      sub->add_option("--max-angular-speed", o.angular_speed, "limit on the angular speed |w|, deg/s");
  o.angular_accel_opt = sub->add_option("--max-angular-accel", o.angular_accel,
                                        "limit on the angular acceleration |dw/dt|, deg/s^2");
  o.speed_opt = sub->add_option("--max-speed", o.speed, "limit on the camera's speed, scene units/s");
  o.accel_opt =
      sub->add_option("--max-accel", o.accel, "limit on the camera's acceleration, scene units/s^2");
  sub->add_flag("--comfort", o.comfort,
                "without --max-angular-speed: pan no faster than one 16:9 image width (at the path's "
                "narrowest fov) per 7 s, RED's rule of thumb against judder");
  sub->footer(
      "Keeps every key's pose, fov, handles and order, holds (their duration) and loops; only the key\n"
      "times change. Limits are kept on the continuous curve as `pathcast metrics` measures it; at\n"
      "least one of them is reached. See docs/check.md.\n"
      "\n"
      "Example:\n"
      "  pathcast retime paths/atrium.yaml -o out/atrium_slow.yaml --max-angular-speed 30 --max-speed 2\n"
      "\n"
      "Exit status: 0 ok, 64 bad command line (a limit that is not positive, none given),\n"
      "65 bad path data, 66 input file missing, 73 output cannot be written.\n");
}

}  // namespace

const DefineCommand kDefineRetime = define_command<RetimeOptions, define_retime, run_retime>;

}  // namespace pathcast::app
