// `pathcast smooth IN -o OUT [--max-deviation D] [--max-angle-deg A] [--keys K] [--plot STEM]`
// (docs/cli.md#smooth, docs/motion.md#smoothing): a dense, jittery track
// (an import, a hand-held or reconstructed camera) as a smooth path that stays
// within D and A of every input key at its time (path/smoothing.h). Prints
// the before/after key count, deviations, RMS jerk and sampled LDLJ.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>

#include "app/commands.h"
#include "app/run_support.h"
#include "base/error.h"
#include "base/format.h"
#include "interop/path_writer.h"
#include "io/diagnostics.h"
#include "io/path_loader.h"
#include "path/metrics.h"
#include "path/smoothing.h"
#include "plot/plot_output.h"

namespace pathcast::app {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct SmoothCliOptions {
  std::string input, output, plot;
  double max_deviation = 0.0, max_angle_deg = 1.0;
  int keys = 0;
  CLI::Option *deviation_opt = nullptr, *keys_opt = nullptr;
};

struct Measures {
  std::size_t keys = 0;
  path::Deviation deviation;
  double rms_jerk = 0, rms_angular_jerk = 0, ldlj_linear = 0, ldlj_angular = 0;
};

Measures measure(const path::PathSpec& spec, const path::PathSpec& input) {
  const path::CameraPath curve(spec);
  const path::PositionMetrics p = path::position_metrics(curve);
  const path::OrientationMetrics o = path::orientation_metrics(curve);
  return {spec.keys.size(),
          path::deviation_from_keys(curve, input),
          p.rms_jerk,
          o.rms_angular_jerk,
          p.ldlj_linear_sampled,
          o.ldlj_angular_sampled};
}

std::string cell(double v) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "+inf" : "-inf";
  return fmt::format("{:.6g}", v == 0.0 ? 0.0 : v);
}

void print_row(const char* label, const char* unit, double before, double after,
               const std::string& note = "") {
  std::printf("  %-24s %-10s %12s %12s%s\n", label, unit, cell(before).c_str(), cell(after).c_str(),
              note.c_str());
}

int run_smooth(const SmoothCliOptions& o) {
  if (o.deviation_opt->count() && !(std::isfinite(o.max_deviation) && o.max_deviation > 0.0))
    throw_usage_error("--max-deviation: expected a distance > 0 in scene units, found " +
                      shortest(o.max_deviation));
  if (!(std::isfinite(o.max_angle_deg) && o.max_angle_deg > 0.0 && o.max_angle_deg < 180.0))
    throw_usage_error("--max-angle-deg: expected an angle in degrees above 0 and below 180, found " +
                      shortest(o.max_angle_deg));
  if (o.keys_opt->count() && o.keys < 2)
    throw_usage_error("--keys: expected a key count of 2 or more, found " + std::to_string(o.keys));

  io::Diagnostics diagnostics;
  const path::PathSpec input = io::load_camera_path(o.input, diagnostics);
  diagnostics.print(stderr);
  if (input.loop)
    throw_usage_error(o.input +
                      " is a loop; smooth works on open paths (a track from its first pose to its last)");
  if (input.timing != path::Timing::Keys)
    throw_usage_error(o.input +
                      " uses 'timing: constant-speed'; smooth fits the keyed times of a 'timing: keys' path");
  if (o.keys_opt->count() && o.keys > static_cast<int>(input.keys.size()))
    throw_usage_error(
        fmt::format("--keys: {} is more than the {} keys of {}", o.keys, input.keys.size(), o.input));

  path::SmoothingOptions options;
  options.max_deviation = o.deviation_opt->count() ? o.max_deviation : path::default_max_deviation(input);
  options.max_angle = o.max_angle_deg * kDeg;
  if (o.keys_opt->count()) options.keys = o.keys;
  const path::SmoothingResult result = path::smooth_path(input, options);
  const auto& d = result.deviation;
  const auto key_time = [&](int i) { return shortest(input.keys[static_cast<std::size_t>(i)].t); };
  if (!result.met)
    throw Error(
        ExitCode::DataError, SourceMark{o.input, 0, 0},
        fmt::format("no smooth path with {} keys stays within {} units and {} deg of every key: the "
                    "closest is {:.6g} units from key {} (t = {} s) and {:.6g} deg from key {} (t = {} s); "
                    "allow more keys (--keys) or a larger --max-deviation / --max-angle-deg",
                    result.spec.keys.size(), shortest(options.max_deviation), shortest(o.max_angle_deg),
                    d.position, d.position_key, key_time(d.position_key), d.angle / kDeg, d.angle_key,
                    key_time(d.angle_key)));

  interop::ImportedPath out;
  out.spec = result.spec;
  out.notes = {fmt::format("Smoothed by `pathcast smooth` from {} ({} keys): {} keys, squad + bezier,",
                           o.input, input.keys.size(), result.spec.keys.size()),
               fmt::format("within {} units and {} deg of every input key at its time",
                           shortest(options.max_deviation), shortest(o.max_angle_deg)),
               fmt::format("(largest found: {:.6g} units at t = {} s, {:.6g} deg at t = {} s).", d.position,
                           key_time(d.position_key), d.angle / kDeg, key_time(d.angle_key))};
  const Measures before = measure(input, input), after = measure(result.spec, input);
  // What we write must load back as the path we measured.
  write_path_file(o.output, interop::write_path_yaml(out), "the smoothed path");
  if (!o.plot.empty()) {
    // The smoothed path first: the plot marks its keys (a dense input's would hide the curves).
    const path::CameraPath before_curve(input), after_curve(result.spec);
    const plot::NamedPath named[] = {
        {fmt::format("smoothed ({} keys)", result.spec.keys.size()), after_curve},
        {fmt::format("input ({} keys)", input.keys.size()), before_curve}};
    plot::write_angular_speed_plot(named, o.plot);
  }

  std::printf("%s -> %s\n", o.input.c_str(), o.output.c_str());
  std::printf("  %-24s %-10s %12s %12s\n", "", "", "before", "after");
  print_row("keys", "", static_cast<double>(before.keys), static_cast<double>(after.keys));
  print_row("max deviation", "units", before.deviation.position, after.deviation.position,
            "   (limit " + cell(options.max_deviation) + ")");
  print_row("max angle", "deg", before.deviation.angle / kDeg, after.deviation.angle / kDeg,
            "   (limit " + cell(o.max_angle_deg) + ")");
  print_row("rms jerk", "units/s^3", before.rms_jerk, after.rms_jerk);
  print_row("rms angular jerk", "rad/s^3", before.rms_angular_jerk, after.rms_angular_jerk);
  print_row("ldlj linear (sampled)", "", before.ldlj_linear, after.ldlj_linear);
  print_row("ldlj angular (sampled)", "", before.ldlj_angular, after.ldlj_angular);
  return std::fflush(stdout) == 0 ? 0 : static_cast<int>(ExitCode::CantCreate);
}

void define_smooth(CLI::App* sub, SmoothCliOptions& o) {
  sub->add_option("IN", o.input, "camera path file (YAML; open, timing: keys), e.g. from `pathcast import`")
      ->required();
  sub->add_option("-o,--output", o.output, "the smoothed path file to write (YAML)")->required();
  o.deviation_opt = sub->add_option(
      "--max-deviation", o.max_deviation,
      "largest distance from any input key's position at its time, scene units (default: 1 % of the "
      "diagonal of the keys' bounding box)");
  sub->add_option("--max-angle-deg", o.max_angle_deg,
                  "largest angle from any input key's orientation at its time, degrees (default: 1)");
  o.keys_opt =
      sub->add_option("--keys", o.keys,
                      "the number of keys to write, evenly spaced in time (default: the fewest of 2 per "
                      "second, then 1.5 times as many each try, then the input's own keys, that meet "
                      "both bounds)");
  sub->add_option("--plot", o.plot,
                  "also write STEM.svg and STEM.png: the angular speed |w(t)| of the input and of the "
                  "smoothed path");
  sub->footer(
      "Fits key positions (bezier) and orientations (squad, in log charts) by least squares with a\n"
      "penalty on the jerk of the curve, as heavy as the two bounds allow; deterministic (same input,\n"
      "same bytes). Writes squad + bezier with the input's fps and fov. See docs/motion.md#smoothing.\n"
      "\n"
      "Examples:\n"
      "  pathcast import camera_path.json -o track.yaml --up z\n"
      "  pathcast smooth track.yaml -o smooth.yaml\n"
      "  pathcast smooth track.yaml -o smooth.yaml --max-deviation 0.05 --max-angle-deg 0.5 --keys 40\n"
      "\n"
      "Exit status: 0 ok, 64 bad command line (a bound that is not positive, --keys below 2 or above\n"
      "the input's keys, a loop or constant-speed path), 65 bad path data or bounds that cannot be met\n"
      "with the keys given, 66 input file missing, 73 output cannot be written.\n");
}

}  // namespace

const DefineCommand kDefineSmooth = define_command<SmoothCliOptions, define_smooth, run_smooth>;

}  // namespace pathcast::app
