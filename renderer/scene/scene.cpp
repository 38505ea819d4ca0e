#include "scene/scene.h"

#include "base/enum_names.h"

namespace pathcast::scene {

namespace {
// In the order of the enum (base/enum_names.h).
constexpr std::string_view kIntegratorNames[] = {"shaded", "ao", "normals", "depth", "albedo"};
}  // namespace

std::string_view to_string(Integrator integrator) { return name_of(kIntegratorNames, integrator, "unknown"); }

std::optional<Integrator> parse_integrator(std::string_view name) {
  return value_of<Integrator>(kIntegratorNames, name);
}

std::string to_string(AovSet aovs) {
  if (!aovs.any()) return "none";
  std::string out;
  auto add = [&out](bool on, const char* name) {
    if (!on) return;
    if (!out.empty()) out += ',';
    out += name;
  };
  add(aovs.z, "Z");
  add(aovs.normal, "N");
  add(aovs.albedo, "albedo");
  return out;
}

}  // namespace pathcast::scene
