#include "output/metrics_json.h"

#include <cmath>
#include <initializer_list>
#include <variant>

namespace pathcast::output {
namespace {

using Json = nlohmann::ordered_json;

Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json numbers(const std::vector<double>& values) {
  Json list = Json::array();
  for (double v : values) list.push_back(number(v));
  return list;
}

// One JSON object of a method's metrics: its fields in the order of the
// table, scalars as numbers (null where not finite), jump lists as arrays.
template <class M>
struct Field {
  const char* name;
  std::variant<double M::*, std::vector<double> M::*> member;
};

template <class M>
Json entry(const M& m, std::initializer_list<Field<M>> fields) {
  Json j = Json::object();
  for (const Field<M>& f : fields) {
    if (const auto* scalar = std::get_if<double M::*>(&f.member))
      j[f.name] = number(m.**scalar);
    else
      j[f.name] = numbers(m.*std::get<std::vector<double> M::*>(f.member));
  }
  return j;
}

Json orientation_entry(const path::OrientationMetrics& m) {
  using O = path::OrientationMetrics;
  return entry<O>(m, {
                         {"max_omega_jump", &O::max_omega_jump},
                         {"max_alpha_jump", &O::max_alpha_jump},
                         {"rms_angular_accel", &O::rms_angular_accel},
                         {"rms_angular_jerk", &O::rms_angular_jerk},
                         {"ldlj_angular", &O::ldlj_angular},
                         {"sparc_angular", &O::sparc_angular},
                         {"total_rotation_deg", &O::total_rotation_deg},
                         {"peak_angular_speed", &O::peak_angular_speed},
                         {"omega_jumps", &O::omega_jumps},
                         {"peak_angular_accel", &O::peak_angular_accel},
                         {"ldlj_angular_sampled", &O::ldlj_angular_sampled},
                         {"sparc_angular_sampled", &O::sparc_angular_sampled},
                     });
}

Json position_entry(const path::PositionMetrics& m) {
  using P = path::PositionMetrics;
  return entry<P>(m, {
                         {"max_velocity_jump", &P::max_velocity_jump},
                         {"max_accel_jump", &P::max_accel_jump},
                         {"rms_jerk", &P::rms_jerk},
                         {"ldlj_linear", &P::ldlj_linear},
                         {"sparc_linear", &P::sparc_linear},
                         {"length", &P::length},
                         {"peak_speed", &P::peak_speed},
                         {"velocity_jumps", &P::velocity_jumps},
                         {"peak_accel", &P::peak_accel},
                         {"ldlj_linear_sampled", &P::ldlj_linear_sampled},
                         {"sparc_linear_sampled", &P::sparc_linear_sampled},
                     });
}

}  // namespace

nlohmann::ordered_json to_json(const MetricsReport& report) {
  Json j = Json::object();
  j["path"] = report.path;
  j["duration"] = number(report.duration);
  j["keys"] = report.keys;
  Json orientation = Json::object(), position = Json::object();
  for (const auto& m : report.orientation)
    orientation[std::string(path::to_string(m.method))] = orientation_entry(m);
  for (const auto& m : report.position) position[std::string(path::to_string(m.method))] = position_entry(m);
  j["orientation"] = std::move(orientation);
  j["position"] = std::move(position);
  return j;
}

}  // namespace pathcast::output
