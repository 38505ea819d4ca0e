// `pathcast import` of a glTF 2.0 camera animation: the chosen camera node's
// world pose at every key time of the animation channels that move it (its
// own and its ancestors'), with the source interpolation mapped to the
// closest pathcast methods (see gltf_import.cpp for the mapping).
#pragma once

#include <optional>
#include <string>

#include "interop/conventions.h"
#include "interop/gltf_document.h"
#include "interop/path_writer.h"

namespace pathcast::interop {

struct ImportOptions {
  std::string camera;                 // node/camera name, or an index among the camera nodes; "" = the first
  UpAxis up = UpAxis::Y;              // the source world's up axis
  std::optional<double> fps;          // the written path's fps (default: the file's, else 30)
  bool nerfstudio_keyframes = false;  // nerfstudio: use `keyframes`, not the dense `camera_path`
};

ImportedPath import_gltf(const GltfDocument& doc, const ImportOptions& options);

// A glTF time (a 32-bit float) read as the frame time k/fps it rounds from,
// when it is within float rounding of one; else unchanged. Keeps frame
// counts and poses exact through a float round trip.
double snap_to_frame(double t, double fps);

}  // namespace pathcast::interop
