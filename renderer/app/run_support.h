// Small pieces the commands share: the thread limit of --threads, the
// warning about triangles the scene build dropped, and writing a camera path
// file that `generate` or `smooth` made.
#pragma once

#include <tbb/global_control.h>

#include <optional>
#include <string>

#include "render/embree_scene.h"

namespace pathcast::app {

// --threads N (N > 0) as a TBB limit that holds while the value lives;
// N <= 0 means every core (no limit).
std::optional<tbb::global_control> thread_limit(int threads);

// One warning line on stderr when the build dropped zero-area triangles.
void warn_dropped_triangles(const std::string& scene_name, const render::EmbreeScene& scene);

// Writes the camera path `text` to `file` atomically, once it loads back as
// a path: a made path that does not is a bug (Error 70, naming `what`, e.g.
// "the generated path"), and nothing is written.
void write_path_file(const std::string& file, const std::string& text, const std::string& what);

}  // namespace pathcast::app
