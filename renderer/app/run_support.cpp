#include "app/run_support.h"

#include <cstdio>

#include "base/error.h"
#include "io/diagnostics.h"
#include "io/path_loader.h"
#include "output/atomic_file.h"

namespace pathcast::app {

std::optional<tbb::global_control> thread_limit(int threads) {
  std::optional<tbb::global_control> limit;
  if (threads > 0)
    limit.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  return limit;
}

void warn_dropped_triangles(const std::string& scene_name, const render::EmbreeScene& scene) {
  if (scene.stats().degenerate_dropped > 0)
    std::fprintf(stderr, "pathcast: %s: warning: dropped %zu degenerate (zero-area) triangles\n",
                 scene_name.c_str(), scene.stats().degenerate_dropped);
}

void write_path_file(const std::string& file, const std::string& text, const std::string& what) {
  io::Diagnostics reload;
  try {
    io::parse_camera_path(text, file, reload);
  } catch (const Error& e) {
    throw Error(ExitCode::Internal, what + " does not load back (a bug): " + e.formatted());
  }
  output::write_file_atomically(file, {reinterpret_cast<const unsigned char*>(text.data()), text.size()});
}

}  // namespace pathcast::app
