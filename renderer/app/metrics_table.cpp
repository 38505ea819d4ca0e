#include "app/metrics_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "path/metrics.h"

namespace pathcast::app {

namespace {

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

// The table's columns: one per measured method.
template <class M>
std::vector<std::string> method_columns(const std::vector<M>& methods) {
  std::vector<std::string> columns;
  for (const M& m : methods) columns.emplace_back(path::to_string(m.method));
  return columns;
}

// A row's values: `field` of each method's metrics.
template <class M, class Field>
std::vector<double> per_method(const std::vector<M>& methods, Field field) {
  std::vector<double> v;
  for (const M& m : methods) v.push_back(field(m));
  return v;
}

}  // namespace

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

void print_metrics_table(std::FILE* out, const output::MetricsReport& report,
                         const std::vector<std::string>& keys) {
  std::fprintf(out, "%s: %d keys, %g s\n\n", report.path.c_str(), report.keys, report.duration);
  auto orientation = [&](auto field) { return per_method(report.orientation, field); };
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
      {"peak angular accel [rad/s^2]", orientation([](const O& m) { return m.peak_angular_accel; })},
      {"LDLJ angular, as seen [-]", orientation([](const O& m) { return m.ldlj_angular_sampled; })},
      {"SPARC angular, as seen [-]", orientation([](const O& m) { return m.sparc_angular_sampled; })},
  };
  for (std::size_t k = 0; k < keys.size(); ++k)
    rows.push_back(
        {"omega jump, " + keys[k] + " [rad/s]", orientation([k](const O& m) { return m.omega_jumps[k]; })});
  print_block(out, "orientation", method_columns(report.orientation), rows);

  auto position = [&](auto field) { return per_method(report.position, field); };
  using P = path::PositionMetrics;
  rows = {
      {"max velocity jump [units/s]", position([](const P& m) { return m.max_velocity_jump; })},
      {"max accel jump [units/s^2]", position([](const P& m) { return m.max_accel_jump; })},
      {"rms jerk [units/s^3]", position([](const P& m) { return m.rms_jerk; })},
      {"LDLJ linear [-]", position([](const P& m) { return m.ldlj_linear; })},
      {"SPARC linear [-]", position([](const P& m) { return m.sparc_linear; })},
      {"length [units]", position([](const P& m) { return m.length; })},
      {"peak speed [units/s]", position([](const P& m) { return m.peak_speed; })},
      {"peak accel [units/s^2]", position([](const P& m) { return m.peak_accel; })},
      {"LDLJ linear, as seen [-]", position([](const P& m) { return m.ldlj_linear_sampled; })},
      {"SPARC linear, as seen [-]", position([](const P& m) { return m.sparc_linear_sampled; })},
  };
  for (std::size_t k = 0; k < keys.size(); ++k)
    rows.push_back({"velocity jump, " + keys[k] + " [units/s]",
                    position([k](const P& m) { return m.velocity_jumps[k]; })});
  std::fputc('\n', out);
  print_block(out, "position", method_columns(report.position), rows);
  std::fputs(
      "\nLDLJ and SPARC are of the speed profile; higher is smoother. LDLJ integrates inside segments\n"
      "only (+inf: no jerk there; the jumps at keys are the rows above). 'As seen': of the profile\n"
      "sampled at the path's frame rate across keys, so a jump at a key counts as jerk.\n"
      "n/a: the profile never moves.\n",
      out);
}

}  // namespace pathcast::app
