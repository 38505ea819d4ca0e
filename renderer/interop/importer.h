// One entry point for `pathcast import`: tells a glTF asset (.gltf JSON or
// .glb container) from a nerfstudio camera path by content, not by name.
#pragma once

#include <string>

#include "interop/gltf_import.h"
#include "interop/path_writer.h"

namespace pathcast::interop {

enum class SourceFormat { Gltf, Nerfstudio };

struct Imported {
  SourceFormat format;
  ImportedPath path;
};

Imported import_camera_path(const std::string& file, const ImportOptions& options);

}  // namespace pathcast::interop
