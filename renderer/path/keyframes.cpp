#include "path/keyframes.h"

#include "base/enum_names.h"

namespace pathcast::path {

namespace {

// In the order of the enums (base/enum_names.h).
constexpr std::string_view kOrientationNames[] = {"slerp", "squad", "squad-uniform", "c2-spline"};
constexpr std::string_view kPositionNames[] = {"linear", "bezier", "lagrange"};
constexpr std::string_view kTimingNames[] = {"keys", "constant-speed"};

}  // namespace

std::string_view to_string(OrientationMethod m) { return name_of(kOrientationNames, m, "?"); }
std::string_view to_string(PositionMethod m) { return name_of(kPositionNames, m, "?"); }
std::string_view to_string(Timing m) { return name_of(kTimingNames, m, "?"); }

std::optional<OrientationMethod> parse_orientation_method(std::string_view name) {
  return value_of<OrientationMethod>(kOrientationNames, name);
}
std::optional<PositionMethod> parse_position_method(std::string_view name) {
  return value_of<PositionMethod>(kPositionNames, name);
}
std::optional<Timing> parse_timing(std::string_view name) { return value_of<Timing>(kTimingNames, name); }

bool supports_loop(PositionMethod m) { return m != PositionMethod::Lagrange; }

std::string loop_unsupported_reason(PositionMethod m) {
  if (supports_loop(m)) return {};
  return std::string(to_string(m)) + " cannot close a loop (it is one polynomial through all keys)";
}

}  // namespace pathcast::path
