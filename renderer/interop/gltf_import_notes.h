// glTF import, the comment lines of the written file (gltf_import.cpp):
// where the path came from, how the source's interpolation maps to
// pathcast's methods, and the conventions converted.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "interop/conventions.h"
#include "interop/gltf_channels.h"
#include "path/keyframes.h"

namespace pathcast::interop::gltf {

// Whether any of the channels interpolates with `i`.
bool any(const std::vector<const Channel*>& cs, Interpolation i);

// What an import found, for the comment lines of the written file.
struct ImportFacts {
  const std::string& file;
  const std::string& cam_label;
  double yfov;
  const Animation& animation;
  const std::vector<Node>& nodes;
  const std::vector<std::string>& extra_notes;
  const std::vector<std::size_t>& chain;
  const path::PathSpec& spec;
  bool exact_handles;
  const std::vector<const Channel*>& moves_position;
  const std::vector<const Channel*>& moves_rotation;
  UpAxis up;
  double fps;
};

std::vector<std::string> import_notes(const ImportFacts& f);

}  // namespace pathcast::interop::gltf
