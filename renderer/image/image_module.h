// The image module (docs/architecture.md#the-image-module): OpenImageIO,
// which pathcast uses to read images and sample textures, lives in a shared
// library of its own, pathcast_oiio.so, loaded with dlopen the first time an
// image is read. Commands that read none (`--version`, `sample`, `metrics`,
// an untextured render to PNG/EXR) never load it.
#pragma once

#include <string>
#include <vector>

#include "image/module_abi.h"

namespace pathcast::image {

inline constexpr const char* kModuleFile = "pathcast_oiio.so";

// Where the module is looked for, in order: $PATHCAST_IMAGE_MODULE if set
// (alone), else next to the executable (the build tree), then
// ../lib/pathcast/ from the executable's folder (an installed prefix).
std::vector<std::string> module_candidates();

// The module, loaded on first use (thread-safe, never unloaded). Throws
// Error(Internal) naming the file tried and dlerror's reason when it cannot
// be loaded (docs/cli.md#exit-statuses); the failure is remembered.
const PcImageModule& image_module();

// Loads the module now: commands that will read images later (a video from
// the frames, compare's panels) call it before they write anything.
void require_image_module();

}  // namespace pathcast::image
