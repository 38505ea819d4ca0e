// `pathcast import` of a nerfstudio camera path (camera_path.json, as its
// viewer writes it for ns-render): either the dense `camera_path` list of
// rendered frames (`camera_to_world` flattened row-major 4×4, `fov` in
// degrees, frame k at k/fps) — the default, since it is exactly what
// nerfstudio renders — or the editable `keyframes` (`matrix`, `fov`, times
// from the transition durations). Matrices are camera-to-world in OpenGL's
// camera convention (looks down −Z, +Y up), as pathcast's.
#pragma once

#include "interop/gltf_import.h"
#include "interop/json_input.h"
#include "interop/path_writer.h"

namespace pathcast::interop {

ImportedPath import_nerfstudio(const JsonRef& root, const ImportOptions& options);

// True when the JSON object looks like a nerfstudio camera path.
bool is_nerfstudio_camera_path(const nlohmann::json& json);

}  // namespace pathcast::interop
