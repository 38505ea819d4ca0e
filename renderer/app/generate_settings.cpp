#include "app/generate_settings.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <vector>

#include "base/enum_names.h"
#include "base/error.h"
#include "base/format.h"

namespace pathcast::app {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// The orbit looks down on its target from 25° above, the dolly comes in
// from 15° above: a turntable's and a push-in's usual angles.
constexpr double kOrbitElevation = 25.0 * kDeg;
constexpr double kDollyElevation = 15.0 * kDeg;
// The dolly ends at this fraction of its start's distance from the target.
constexpr double kDollyNear = 0.5;
// The flyover flies above the box's top by this fraction of its longer side.
constexpr double kFlyoverAbove = 0.3;
// Default heights keep this many clearances above the ground.
constexpr double kAboveGround = 1.5;
constexpr double kMaxCoordinate = 1e9;  // as in files (docs/formats.md#rules-common-to-every-file)

void require(bool ok, const std::string& message) {
  if (!ok) throw_usage_error(message);
}

void positive(const GenerateCliOptions& o, const char* name, double v, double max, const char* what) {
  if (!o.given(name)) return;
  require(std::isfinite(v) && v > 0.0 && v <= max,
          fmt::format("{}: expected {} above 0 and at most {}, found {}", name, what, shortest(max),
                      shortest(v)));
}

void whole(const GenerateCliOptions& o, const char* name, int v, int min, int max, const char* what) {
  if (!o.given(name)) return;
  require(v >= min && v <= max,
          fmt::format("{}: expected {} from {} to {}, found {}", name, what, min, max, v));
}

// Derived values are rounded to a thousandth of the scene's scale (a power
// of ten), so the file's header and look_at read as a person would write
// them; the keys are computed from the rounded values, so nothing is lost.
struct Tidy {
  int decimals = 0;
  explicit Tidy(double scale)
      : decimals(std::clamp(3 - static_cast<int>(std::floor(std::log10(scale))), 0, 12)) {}
  // Through decimal text: the double nearest "31.86", which reads back as it.
  double operator()(double v) const { return std::stod(fmt::format("{:.{}f}", v, decimals)); }
  glm::dvec3 operator()(const glm::dvec3& p) const { return {(*this)(p.x), (*this)(p.y), (*this)(p.z)}; }
};

// The KIND names, in the order of the enum (base/enum_names.h).
constexpr std::string_view kKindNames[] = {"orbit", "dolly", "flyover"};

std::string point_text(const glm::dvec3& p) { return fmt::format("({:.4g}, {:.4g}, {:.4g})", p.x, p.y, p.z); }

}  // namespace

bool GenerateCliOptions::given(const char* name) const {
  const CLI::Option* opt = cli ? cli->get_option_no_throw(name) : nullptr;
  return opt && opt->count() > 0;
}

const char* to_string(GenerateKind kind) {
  return name_of(kKindNames, kind, "orbit").data();  // literals: data() ends in '\0'
}

glm::dvec3 parse_point(const std::string& option, const std::string& text) {
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    double v = 0.0;
    const char* end = item.data() + item.size();
    const auto [ptr, ec] = std::from_chars(item.data(), end, v);
    if (item.empty() || ec != std::errc() || ptr != end || !std::isfinite(v) || std::abs(v) > kMaxCoordinate)
      throw_usage_error(
          fmt::format("{}: expected a point X,Y,Z (three numbers of magnitude at most 1e9), "
                      "found '{}'",
                      option, shown(text)));
    values.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (values.size() != 3)
    throw_usage_error(fmt::format("{}: expected a point X,Y,Z (three numbers), found {} in '{}'", option,
                                  values.size(), shown(text)));
  return {values[0], values[1], values[2]};
}

GenerateKind validate_generate_options(const GenerateCliOptions& o) {
  const std::optional<GenerateKind> parsed = value_of<GenerateKind>(kKindNames, o.kind);
  if (!parsed)
    throw_usage_error(fmt::format("KIND: expected orbit, dolly or flyover, found '{}'", shown(o.kind)));
  const GenerateKind kind = *parsed;

  positive(o, "--duration", o.duration, 1e6, "a duration in seconds");
  positive(o, "--fps", o.fps, 1000.0, "a frame rate");
  if (o.given("--fov"))
    require(std::isfinite(o.fov) && o.fov > 0.0 && o.fov < 180.0,
            "--fov: expected a vertical field of view in degrees above 0 and below 180, found " +
                shortest(o.fov));
  positive(o, "--clearance", o.clearance, kMaxCoordinate, "a distance in scene units");
  positive(o, "--radius", o.radius, kMaxCoordinate, "a radius in scene units");
  positive(o, "--height", o.height, kMaxCoordinate, "a height above the ground in scene units");
  positive(o, "--turns", o.turns, 1000.0, "a number of turns");
  const int min_keys = kind == GenerateKind::Orbit ? 3 : 2;
  whole(o, "--keys", o.keys, min_keys, 10000,
        kind == GenerateKind::Orbit ? "keys per turn" : "a number of keys");
  whole(o, "--passes", o.passes, 1, 100, "a number of passes");
  require(o.duration * o.fps <= 1e7, "--duration and --fps: a path may have at most 10 million frames");

  // Options of another kind are mistakes, not silently ignored.
  const std::vector<std::pair<const char*, std::vector<GenerateKind>>> owners = {
      {"--radius", {GenerateKind::Orbit}},
      {"--turns", {GenerateKind::Orbit}},
      {"--target", {GenerateKind::Orbit, GenerateKind::Dolly}},
      {"--height", {GenerateKind::Orbit, GenerateKind::Flyover}},
      {"--from", {GenerateKind::Dolly}},
      {"--to", {GenerateKind::Dolly}},
      {"--passes", {GenerateKind::Flyover}}};
  for (const auto& [name, kinds] : owners) {
    if (!o.given(name)) continue;
    bool ok = false;
    for (GenerateKind k : kinds) ok |= k == kind;
    if (!ok) {
      std::string list;
      for (GenerateKind k : kinds) list += (list.empty() ? "" : " and ") + std::string(to_string(k));
      throw_usage_error(fmt::format("{}: only for {}, not for {}", name, list, to_string(kind)));
    }
  }
  if (o.given("--target")) parse_point("--target", o.target);
  if (o.given("--from")) parse_point("--from", o.from);
  if (o.given("--to")) parse_point("--to", o.to);
  return kind;
}

GeneratePlan plan_generate(const GenerateCliOptions& o, GenerateKind kind, const generate::SceneBox& box,
                           double aspect, double clearance, double scale) {
  const double floor = kAboveGround * clearance;
  GeneratePlan p;
  p.kind = kind;
  p.timing = {o.duration, o.fps, o.fov};
  const Tidy tidy(generate::framing_distance(box, o.fov));
  const glm::dvec3 target = o.given("--target") ? parse_point("--target", o.target) : tidy(box.centre());

  switch (kind) {
    case GenerateKind::Orbit: {
      const double distance = generate::framing_distance(box, o.fov, aspect, kOrbitElevation / kDeg, true);
      generate::OrbitSettings& orbit = p.orbit;
      orbit.target = target;
      orbit.turns = o.turns;
      orbit.keys_per_turn = o.given("--keys") ? o.keys : generate::kOrbitKeysPerTurn;
      const bool radius_given = o.given("--radius"), height_given = o.given("--height");
      double y = std::max(target.y + distance * std::sin(kOrbitElevation), box.ground() + floor);
      double r = distance * std::cos(kOrbitElevation);
      if (height_given) {
        y = box.ground() + o.height;
        r = std::sqrt(
            std::max(distance * distance - (y - target.y) * (y - target.y), 0.25 * distance * distance));
      }
      if (radius_given) {
        r = o.radius;
        if (!height_given) y = std::max(target.y + r * std::tan(kOrbitElevation), box.ground() + floor);
      }
      orbit.radius = radius_given ? r : tidy(r * scale);
      orbit.height = height_given ? y : tidy(target.y + (y - target.y) * scale);
      p.movable = !(radius_given && height_given);
      p.what = fmt::format("radius {:.4g}, height {:.4g} above the ground, around {}", orbit.radius,
                           orbit.height - box.ground(), point_text(target));
      break;
    }
    case GenerateKind::Dolly: {
      const double distance = generate::framing_distance(box, o.fov, aspect, kDollyElevation / kDeg, false);
      generate::DollySettings& dolly = p.dolly;
      dolly.target = target;
      dolly.keys = o.given("--keys") ? o.keys : 2;
      const bool from_given = o.given("--from"), to_given = o.given("--to");
      // Steeper than 15° when the near end would be closer to the ground
      // than it may come (at most 60°).
      const double near_rise = (box.ground() + floor - target.y) / (kDollyNear * distance);
      const double elevation =
          std::max(kDollyElevation, std::asin(std::clamp(near_rise, -1.0, std::sin(60.0 * kDeg))));
      const glm::dvec3 dir{0.0, std::sin(elevation), std::cos(elevation)};
      glm::dvec3 from = target + distance * dir, to = target + kDollyNear * distance * dir;
      if (from_given) from = parse_point("--from", o.from);
      if (to_given) to = parse_point("--to", o.to);
      if (from_given && !to_given) to = target + kDollyNear * (from - target);
      if (to_given && !from_given) {
        const double near = glm::length(to - target);
        if (near > 0.0) from = target + (to - target) * (std::max(distance, near / kDollyNear) / near);
      }
      dolly.from = from_given ? from : tidy(target + (from - target) * scale);
      dolly.to = to_given ? to : tidy(target + (to - target) * scale);
      p.movable = !(from_given && to_given);
      p.what = fmt::format("from {} to {}, looking at {}", point_text(dolly.from), point_text(dolly.to),
                           point_text(target));
      break;
    }
    case GenerateKind::Flyover: {
      generate::FlyoverSettings& fly = p.flyover;
      fly.box = box;
      fly.passes = o.passes;
      fly.keys_per_pass = o.given("--keys") ? o.keys : 2;
      const glm::dvec3 size = box.size();
      const double above = std::max(size.y + kFlyoverAbove * std::max(size.x, size.z), size.y + floor);
      fly.height =
          box.ground() + (o.given("--height") ? o.height : tidy((above > 0.0 ? above : 1.0) * scale));
      p.movable = !o.given("--height");
      p.what = fmt::format("{} pass{} at height {:.4g} above the ground", fly.passes,
                           fly.passes == 1 ? "" : "es", fly.height - box.ground());
      break;
    }
  }
  return p;
}

}  // namespace pathcast::app
