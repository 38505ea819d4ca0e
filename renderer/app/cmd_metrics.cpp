// `pathcast metrics PATH [--orientation M1,M2,…] [--position P1,P2,…] [--json]`
// (SPEC §5, §8): the smoothness metrics of every requested method, as an
// aligned table (rows = metrics, columns = methods) or as the JSON of §5.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/commands.h"
#include "base/error.h"
#include "io/diagnostics.h"
#include "io/metrics_json.h"
#include "io/path_loader.h"
#include "path/camera_path.h"
#include "path/metrics.h"

namespace pathcast::app {
namespace {

struct MetricsOptions {
  std::string path;
  std::string orientation;  // comma list; empty = the file's method
  std::string position;
  bool json = false;
};

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto first = item.find_first_not_of(" \t"), last = item.find_last_not_of(" \t");
    items.push_back(first == std::string::npos ? std::string() : item.substr(first, last - first + 1));
    if (comma == std::string::npos) return items;
    start = comma + 1;
  }
}

// Every name the path module accepts, for the error message. The candidates
// include methods the SPEC names that this build may not have yet.
template <class Parse>
std::string valid_names(Parse parse, std::initializer_list<std::string_view> candidates) {
  std::string out;
  for (auto name : candidates)
    if (parse(name)) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

// Parses a --orientation/--position list (exit 64 on an unknown or empty
// name, listing the valid ones); repeated names are kept once. An empty
// text gives an empty list: the caller uses the file's method.
template <class Method, class Parse>
std::vector<Method> parse_methods(const std::string& option, const std::string& text, Parse parse,
                                  std::initializer_list<std::string_view> candidates) {
  std::vector<Method> methods;
  if (text.empty()) return methods;
  for (const auto& name : split_list(text)) {
    if (name.empty())
      throw Error(ExitCode::Usage, fmt::format("{}: empty method name in '{}' (valid: {})", option, text,
                                               valid_names(parse, candidates)));
    const std::optional<Method> m = parse(name);
    if (!m)
      throw Error(ExitCode::Usage, fmt::format("{}: unknown method '{}' (valid: {})", option, name,
                                               valid_names(parse, candidates)));
    bool seen = false;
    for (auto have : methods) seen = seen || have == *m;
    if (!seen) methods.push_back(*m);
  }
  return methods;
}

// ---- the table -------------------------------------------------------------

std::string cell(double v) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "+inf" : "-inf";
  return fmt::format("{:.6g}", v == 0.0 ? 0.0 : v);  // no "-0"
}

struct Row {
  std::string label;
  std::vector<double> values;  // one per column
};

void print_block(std::FILE* out, const std::string& title, const std::vector<std::string>& columns,
                 const std::vector<Row>& rows) {
  std::size_t label_width = title.size();
  for (const auto& r : rows) label_width = std::max(label_width, r.label.size() + 2);
  std::vector<std::size_t> widths;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    std::size_t w = columns[c].size();
    for (const auto& r : rows) w = std::max(w, cell(r.values[c]).size());
    widths.push_back(w + 2);
  }
  std::string line = fmt::format("{:<{}}", title, label_width);
  for (std::size_t c = 0; c < columns.size(); ++c) line += fmt::format("{:>{}}", columns[c], widths[c]);
  std::fprintf(out, "%s\n", line.c_str());
  for (const auto& r : rows) {
    line = fmt::format("  {:<{}}", r.label, label_width - 2);
    for (std::size_t c = 0; c < columns.size(); ++c)
      line += fmt::format("{:>{}}", cell(r.values[c]), widths[c]);
    std::fprintf(out, "%s\n", line.c_str());
  }
}

// "key 2 (t=3.5 s)" for each interior key, in the order of the jump lists.
std::vector<std::string> key_labels(const path::CameraPath& path, int keys) {
  std::vector<std::string> labels;
  int index = path.is_loop() ? 0 : 1;
  for (double t : path::interior_key_times(path)) {
    labels.push_back(fmt::format("key {} (t={:g} s)", index, t));
    index = (index + 1) % keys;
  }
  return labels;
}

void print_table(std::FILE* out, const io::MetricsReport& report, const std::vector<std::string>& keys) {
  std::fprintf(out, "%s: %d keys, %g s\n\n", report.path.c_str(), report.keys, report.duration);
  std::vector<std::string> columns;
  for (const auto& m : report.orientation) columns.emplace_back(path::to_string(m.method));
  auto orientation = [&](auto field) {
    std::vector<double> v;
    for (const auto& m : report.orientation) v.push_back(field(m));
    return v;
  };
  using O = path::OrientationMetrics;
  std::vector<Row> rows = {
      {"max omega jump [rad/s]", orientation([](const O& m) { return m.max_omega_jump; })},
      {"max alpha jump [rad/s^2]", orientation([](const O& m) { return m.max_alpha_jump; })},
      {"rms angular accel [rad/s^2]", orientation([](const O& m) { return m.rms_angular_accel; })},
      {"rms angular jerk [rad/s^3]", orientation([](const O& m) { return m.rms_angular_jerk; })},
      {"LDLJ angular [-]", orientation([](const O& m) { return m.ldlj_angular; })},
      {"SPARC angular [-]", orientation([](const O& m) { return m.sparc_angular; })},
      {"total rotation [deg]", orientation([](const O& m) { return m.total_rotation_deg; })},
      {"peak angular speed [rad/s]", orientation([](const O& m) { return m.peak_angular_speed; })},
  };
  for (std::size_t k = 0; k < keys.size(); ++k)
    rows.push_back(
        {"omega jump, " + keys[k] + " [rad/s]", orientation([k](const O& m) { return m.omega_jumps[k]; })});
  print_block(out, "orientation", columns, rows);

  columns.clear();
  for (const auto& m : report.position) columns.emplace_back(path::to_string(m.method));
  auto position = [&](auto field) {
    std::vector<double> v;
    for (const auto& m : report.position) v.push_back(field(m));
    return v;
  };
  using P = path::PositionMetrics;
  rows = {
      {"max velocity jump [units/s]", position([](const P& m) { return m.max_velocity_jump; })},
      {"max accel jump [units/s^2]", position([](const P& m) { return m.max_accel_jump; })},
      {"rms jerk [units/s^3]", position([](const P& m) { return m.rms_jerk; })},
      {"LDLJ linear [-]", position([](const P& m) { return m.ldlj_linear; })},
      {"SPARC linear [-]", position([](const P& m) { return m.sparc_linear; })},
      {"length [units]", position([](const P& m) { return m.length; })},
      {"peak speed [units/s]", position([](const P& m) { return m.peak_speed; })},
  };
  for (std::size_t k = 0; k < keys.size(); ++k)
    rows.push_back({"velocity jump, " + keys[k] + " [units/s]",
                    position([k](const P& m) { return m.velocity_jumps[k]; })});
  std::fputc('\n', out);
  print_block(out, "position", columns, rows);
  std::fputs(
      "\nLDLJ and SPARC are of the speed profile; higher is smoother. LDLJ integrates inside segments\n"
      "only (+inf: no jerk there; the jumps at keys are the rows above). n/a: the profile never moves.\n",
      out);
}

int run_metrics(const MetricsOptions& options) {
  // Usage errors (64) come before the file is read.
  auto o_methods = parse_methods<path::OrientationMethod>("--orientation", options.orientation,
                                                          path::parse_orientation_method,
                                                          {"slerp", "squad", "squad-uniform", "c2-spline"});
  auto p_methods = parse_methods<path::PositionMethod>(
      "--position", options.position, path::parse_position_method, {"linear", "bezier", "lagrange"});

  io::Diagnostics diagnostics;
  const path::PathSpec spec = io::load_camera_path(options.path, diagnostics);
  diagnostics.print(stderr);
  if (o_methods.empty()) o_methods.push_back(spec.orientation);
  if (p_methods.empty()) p_methods.push_back(spec.position);
  for (auto p : p_methods)
    if (spec.loop && p == path::PositionMethod::Lagrange)
      throw Error(ExitCode::Usage, "--position: lagrange is not available on a loop");

  const path::CameraPath file_path(spec);
  io::MetricsReport report;
  report.path = options.path;
  report.duration = file_path.end_time() - file_path.start_time();
  report.keys = static_cast<int>(spec.keys.size());
  // Each method is measured with the file's method for the other half, which
  // matters once timing couples them (constant-speed re-timing).
  for (auto o : o_methods)
    report.orientation.push_back(path::orientation_metrics(path::CameraPath(spec, o, spec.position)));
  for (auto p : p_methods)
    report.position.push_back(path::position_metrics(path::CameraPath(spec, spec.orientation, p)));

  if (options.json) {
    std::fprintf(stdout, "%s\n", io::to_json(report).dump(2).c_str());
  } else {
    print_table(stdout, report, key_labels(file_path, report.keys));
  }
  return std::fflush(stdout) == 0 ? 0 : static_cast<int>(ExitCode::CantCreate);
}

}  // namespace

Command add_metrics_command(CLI::App& cli) {
  auto options = std::make_shared<MetricsOptions>();
  CLI::App* sub =
      cli.add_subcommand("metrics", "Smoothness metrics of a camera path, per interpolation method");
  sub->add_option("PATH", options->path, "camera path file (YAML)")->required();
  sub->add_option("--orientation", options->orientation,
                  "orientation methods to measure, comma-separated (default: the file's)");
  sub->add_option("--position", options->position,
                  "position methods to measure, comma-separated (default: the file's)");
  sub->add_flag("--json", options->json, "print the metrics as one JSON document instead of a table");
  return {sub, [options] { return run_metrics(*options); }};
}

}  // namespace pathcast::app
