// Runs the built `pathcast` binary (env PATHCAST_EXE, set by ctest) with
// arguments and captures its exit status, stdout and stderr.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace pathcast::testing {

// The source tree, and the scene and the short path most tests render.
inline const std::filesystem::path kSource{PATHCAST_SOURCE_DIR};
inline const std::string kScene = (kSource / "scenes" / "primitives.yaml").string();
inline const std::string kShort = (kSource / "tests" / "data" / "render" / "short.yaml").string();

struct RunResult {
  int status = -1;  // exit status, or 128 + signal
  std::string out, err;
};

// `stdout_path`, when given, receives stdout instead of a capture file
// (e.g. /dev/full); `out` is then empty.
RunResult run_pathcast(const std::vector<std::string>& args, const std::string& stdout_path = "");

// Starts PATHCAST_EXE with `args`: stdin from /dev/null, stdout and stderr
// into files (never pipes: nothing can block on a full one). `envp` null
// means this process's environment. Returns the child's pid (not waited for).
pid_t spawn_pathcast(const std::vector<std::string>& args, const std::string& out_path,
                     const std::string& err_path, char* const* envp = nullptr);

// The codec of a video's first stream as ffprobe names it ("h264", "vp9",
// "prores"), or ffprobe's message when it cannot tell.
std::string video_codec(const std::filesystem::path& video);

// The bytes of `file` ("" when it cannot be read).
std::string read_bytes(const std::filesystem::path& file);

// Lines of `text` (without their '\n').
std::vector<std::string> lines_of(const std::string& text);

// A scratch directory for this test binary under the build tree.
std::string scratch_dir();

}  // namespace pathcast::testing
