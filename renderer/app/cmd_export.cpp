// `pathcast export PATH --format gltf|nerfstudio -o FILE [--fps N]`: the
// interpolated camera baked at the path's fps (one sample per frame, docs/motion.md#conventions)
// into a glTF 2.0 animated camera (.gltf with the buffer embedded, or .glb)
// or a nerfstudio camera_path.json, so other tools can play it back.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "app/commands.h"
#include "app/method_list.h"
#include "app/version.h"
#include "base/error.h"
#include "interop/exporter.h"
#include "interop/path_writer.h"
#include "io/diagnostics.h"
#include "io/path_loader.h"
#include "output/atomic_file.h"

namespace pathcast::app {

namespace {

struct ExportCliOptions {
  std::string input, output, format, up = "y", orientation, position;
  double fps = 0.0;
  int width = 1280, height = 720;
  CLI::Option* fps_option = nullptr;
};

int run_export(const ExportCliOptions& o) {
  const auto up = interop::parse_up_axis(o.up);
  if (!up) throw_usage_error("--up: expected y or z, found '" + o.up + "'");
  if (o.format == "gltf" && *up != interop::UpAxis::Y)
    throw_usage_error("--up z: glTF is +Y up by definition; --up applies to --format nerfstudio");
  if (o.fps_option->count() && !(std::isfinite(o.fps) && o.fps > 0.0 && o.fps <= 1e4))
    throw_usage_error("--fps: expected a number of frames per second > 0, found " + interop::shortest(o.fps));
  if (o.width < 1 || o.height < 1) throw_usage_error("--width/--height: expected sizes >= 1");
  const auto orientations = parse_orientation_list("--orientation", o.orientation);
  const auto positions = parse_position_list("--position", o.position);
  if (orientations.size() > 1 || positions.size() > 1)
    throw_usage_error("--orientation/--position: expected one method each");

  io::Diagnostics diagnostics;
  path::PathSpec spec = io::load_camera_path(o.input, diagnostics);
  diagnostics.print(stderr);
  if (o.fps_option->count()) {
    const double span = (spec.loop ? spec.duration : spec.keys.back().t) - spec.keys.front().t;
    if (span * o.fps + 1.0 > io::kMaxFrames) throw_usage_error("--fps: too many frames");
    spec.fps = o.fps;
  }
  const auto orientation = orientations.empty() ? spec.orientation : orientations[0];
  const auto position = positions.empty() ? spec.position : positions[0];
  check_position_on_loop(position, spec.loop, o.input);
  const path::CameraPath camera(spec, orientation, position);
  const auto frames = interop::bake(camera);
  if (frames.size() < 2)
    throw Error(ExitCode::DataError, SourceMark{o.input, 0, 0},
                "the path has a single frame at " + interop::shortest(spec.fps) +
                    " fps: an exported animation needs at least 2");

  interop::ExportSettings settings;
  settings.generator = "pathcast " PATHCAST_VERSION_STRING;
  settings.width = o.width;
  settings.height = o.height;
  settings.up = *up;
  std::string bytes;
  if (o.format == "gltf") {
    const std::string ext = std::filesystem::path(o.output).extension().string();
    if (ext != ".gltf" && ext != ".glb")
      throw_usage_error("-o " + o.output + ": expected a .gltf or .glb file name for --format gltf");
    bool fov_varies = false;
    bytes = interop::export_gltf(frames, spec.fps, settings, ext == ".glb", fov_varies);
    if (fov_varies)
      std::fprintf(
          stderr,
          "pathcast: warning: %s: the field of view changes along the path; it is animated with "
          "KHR_animation_pointer, and viewers without that extension keep the first frame's %s degrees\n",
          o.output.c_str(), interop::shortest(frames.front().fov_deg).c_str());
  } else {
    bytes = interop::export_nerfstudio(frames, camera, settings);
  }
  output::write_file_atomically(o.output,
                                {reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size()});
  std::fprintf(stderr, "pathcast: wrote %s: %zu frames at %s fps (%s + %s)\n", o.output.c_str(),
               frames.size(), interop::shortest(spec.fps).c_str(),
               std::string(path::to_string(orientation)).c_str(),
               std::string(path::to_string(position)).c_str());
  return 0;
}

void define_export(CLI::App* sub, ExportCliOptions& o) {
  add_path_argument(*sub, o.input, "camera path file (YAML)");
  sub->add_option("--format", o.format, "gltf or nerfstudio")
      ->required()
      ->check(CLI::IsMember({"gltf", "nerfstudio"}));
  sub->add_option("-o,--output", o.output, "the file to write (.gltf/.glb, or .json)")->required();
  o.fps_option = sub->add_option("--fps", o.fps, "samples per second (default: the path's fps)");
  sub->add_option("--orientation", o.orientation, "orientation method (default: the file's)");
  sub->add_option("--position", o.position, "position method (default: the file's)");
  sub->add_option("--up", o.up, "nerfstudio: the target world's up axis, y (default) or z");
  sub->add_option("--width", o.width, "image width for the camera's aspect (default 1280)");
  sub->add_option("--height", o.height, "image height (default 720)");
  sub->footer(
      "One sample per frame of the path (docs/motion.md#frames-and-time), LINEAR samplers in glTF: any "
      "viewer plays it.\n"
      "Importing the result back gives every sampled pose again (glTF stores 32-bit floats).\n"
      "\n"
      "Examples:\n"
      "  pathcast export paths/orbit.yaml --format gltf -o orbit.glb\n"
      "  pathcast export paths/orbit.yaml --format nerfstudio -o camera_path.json --up z\n"
      "\n"
      "Exit status: 0 ok, 64 bad command line, 65 bad path file, 66 path file missing, 73 cannot write.\n");
}

}  // namespace

const DefineCommand kDefineExport = define_command<ExportCliOptions, define_export, run_export>;

}  // namespace pathcast::app
