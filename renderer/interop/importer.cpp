#include "interop/importer.h"

#include "base/error.h"
#include "interop/json_input.h"
#include "interop/nerfstudio_import.h"

namespace pathcast::interop {

Imported import_camera_path(const std::string& file, const ImportOptions& options) {
  const std::string bytes = read_file_bytes(file);
  if (bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0)
    return {SourceFormat::Gltf, import_gltf(GltfDocument::load(file), options)};
  const nlohmann::json json = parse_json(bytes, file);
  if (json.is_object() && json.contains("asset"))
    return {SourceFormat::Gltf, import_gltf(GltfDocument::load(file), options)};
  if (is_nerfstudio_camera_path(json)) {
    if (!options.camera.empty())
      throw Error(ExitCode::Usage, SourceMark{file, 0, 0},
                  "--camera: a nerfstudio camera path has a single camera");
    return {SourceFormat::Nerfstudio, import_nerfstudio(JsonRef(json, file), options)};
  }
  throw Error(ExitCode::DataError, SourceMark{file, 0, 0},
              "/: expected a glTF 2.0 asset (an object with 'asset') or a nerfstudio camera path (an object "
              "with 'camera_path' or 'keyframes'), found " +
                  describe(json));
}

}  // namespace pathcast::interop
