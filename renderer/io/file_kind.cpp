#include "io/file_kind.h"

#include <array>
#include <string>

#include "base/enum_names.h"
#include "base/error.h"

namespace pathcast::io {

namespace {

constexpr std::array kKinds = {FileKind::CameraPath, FileKind::Scene, FileKind::Jobs};

// In the order of the enum (base/enum_names.h).
constexpr std::string_view kDescriptions[] = {"a camera path file", "a scene file", "a jobs file"};
constexpr std::string_view kTags[] = {"camera-path", "scene", "batch"};

std::string_view kind_description(FileKind kind) { return name_of(kDescriptions, kind, ""); }

}  // namespace

std::string_view kind_tag(FileKind kind) { return name_of(kTags, kind, ""); }

void require_file_kind(const YamlNode& root, FileKind expected, std::string_view what) {
  std::array<bool, kKinds.size()> seen{};
  for (auto it = root.yaml().begin(); it != root.yaml().end(); ++it) {
    if (!it->first.IsScalar()) continue;
    for (std::size_t k = 0; k < kKinds.size(); ++k)
      if (it->first.Scalar() == kind_tag(kKinds[k])) seen[k] = true;
  }
  const auto expected_index = static_cast<std::size_t>(expected);
  if (seen[expected_index]) return;
  std::string message = "missing '" + std::string(kind_tag(expected)) + ": 1': expected " + std::string(what);
  for (std::size_t k = 0; k < kKinds.size(); ++k)
    if (seen[k]) message += "; this looks like " + std::string(kind_description(kKinds[k]));
  throw_data_error(root.mark(), message);
}

}  // namespace pathcast::io
