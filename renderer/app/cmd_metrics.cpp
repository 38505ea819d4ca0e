// `pathcast metrics PATH [--orientation M1,M2,…] [--position P1,P2,…] [--json]`
// (docs/motion.md#smoothness-metrics, docs/cli.md): the smoothness metrics of every requested method, as an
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
#include "app/method_list.h"
#include "app/metrics_table.h"
#include "base/error.h"
#include "io/diagnostics.h"
#include "io/path_loader.h"
#include "output/metrics_json.h"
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

int run_metrics(const MetricsOptions& options) {
  // Usage errors (64) come before the file is read.
  auto o_methods = parse_orientation_list("--orientation", options.orientation);
  auto p_methods = parse_position_list("--position", options.position);

  io::Diagnostics diagnostics;
  const path::PathSpec spec = io::load_camera_path(options.path, diagnostics);
  diagnostics.print(stderr);
  if (o_methods.empty()) o_methods.push_back(spec.orientation);
  if (p_methods.empty()) p_methods.push_back(spec.position);
  for (auto p : p_methods) check_position_on_loop(p, spec.loop, options.path);

  const path::CameraPath file_path(spec);
  output::MetricsReport report;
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
    std::fprintf(stdout, "%s\n", output::to_json(report).dump(2).c_str());
  } else {
    print_metrics_table(stdout, report, key_labels(file_path, report.keys));
  }
  return std::fflush(stdout) == 0 ? 0 : static_cast<int>(ExitCode::CantCreate);
}

void define_metrics(CLI::App* sub, MetricsOptions& options) {
  add_path_argument(*sub, options.path, "camera path file (YAML)");
  sub->add_option("--orientation", options.orientation,
                  "orientation methods to measure, comma-separated (default: the file's)");
  sub->add_option("--position", options.position,
                  "position methods to measure, comma-separated (default: the file's)");
  sub->add_flag("--json", options.json, "print the metrics as one JSON document instead of a table");
}

}  // namespace

const DefineCommand kDefineMetrics = define_command<MetricsOptions, define_metrics, run_metrics>;

}  // namespace pathcast::app
