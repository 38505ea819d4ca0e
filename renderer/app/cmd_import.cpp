// `pathcast import FILE -o PATH.yaml [--camera NAME|INDEX] [--up y|z] [--fps N] [--keyframes]`:
// a camera move from glTF 2.0 (.gltf/.glb) or nerfstudio (camera_path.json)
// written as a normal, commented pathcast camera path (docs/formats.md#camera-path-files). The file is
// checked by loading it back before it is written.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "app/commands.h"
#include "base/error.h"
#include "interop/importer.h"
#include "io/diagnostics.h"
#include "io/path_loader.h"
#include "output/atomic_file.h"

namespace pathcast::app {

namespace {

struct ImportCliOptions {
  std::string input, output, camera, up = "y";
  double fps = 0.0;
  bool keyframes = false;
  CLI::Option* fps_option = nullptr;
};

int run_import(const ImportCliOptions& o) {
  interop::ImportOptions options;
  options.camera = o.camera;
  const auto up = interop::parse_up_axis(o.up);
  if (!up) throw_usage_error("--up: expected y or z, found '" + o.up + "'");
  options.up = *up;
  if (o.fps_option->count()) {
    if (!(std::isfinite(o.fps) && o.fps > 0.0 && o.fps <= 1e4))
      throw_usage_error("--fps: expected a number of frames per second > 0, found " +
                        interop::shortest(o.fps));
    options.fps = o.fps;
  }
  options.nerfstudio_keyframes = o.keyframes;

  const interop::Imported imported = interop::import_camera_path(o.input, options);
  if (o.keyframes && imported.format != interop::SourceFormat::Nerfstudio)
    throw_usage_error("--keyframes applies to nerfstudio camera paths; " + o.input + " is glTF");
  const std::string text = interop::write_path_yaml(imported.path);

  // What we write must be a path pathcast reads: load it back first.
  io::Diagnostics diagnostics;
  try {
    io::parse_camera_path(text, o.output, diagnostics);
  } catch (const Error& e) {
    throw Error(ExitCode::Internal, "the imported path does not load back (a bug): " + e.formatted());
  }
  output::write_file_atomically(o.output, {reinterpret_cast<const unsigned char*>(text.data()), text.size()});
  const auto& spec = imported.path.spec;
  std::fprintf(stderr, "pathcast: wrote %s: %zu keys, %s to %s s, orientation %s, position %s\n",
               o.output.c_str(), spec.keys.size(), interop::shortest(spec.keys.front().t).c_str(),
               interop::shortest(spec.loop ? spec.duration : spec.keys.back().t).c_str(),
               std::string(path::to_string(spec.orientation)).c_str(),
               std::string(path::to_string(spec.position)).c_str());
  return 0;
}

void define_import(CLI::App* sub, ImportCliOptions& o) {
  sub->add_option("FILE", o.input, "glTF 2.0 (.gltf, .glb) or nerfstudio camera_path.json")->required();
  sub->add_option("-o,--output", o.output, "the camera path to write (YAML)")->required();
  sub->add_option(
      "--camera", o.camera,
      "glTF: the camera node or camera NAME, or INDEX among the camera nodes (default: the first)");
  sub->add_option("--up", o.up,
                  "the source world's up axis: y (glTF, default) or z (Blender, most nerfstudio scenes)");
  o.fps_option = sub->add_option("--fps", o.fps, "fps of the written path (default: the source's, else 30)");
  sub->add_flag("--keyframes", o.keyframes,
                "nerfstudio: import the editable keyframes instead of the dense camera_path");
  sub->footer(
      "glTF: the camera's animation (translation/rotation/scale channels of the camera node and its\n"
      "parents; STEP, LINEAR, CUBICSPLINE) becomes keys at every key time; LINEAR -> slerp + linear,\n"
      "CUBICSPLINE -> squad + bezier (an exact Bezier with handles for a translation), STEP -> holds.\n"
      "nerfstudio: the dense camera_path (what ns-render renders) or, with --keyframes, the keyframes.\n"
      "The written file says where it came from and which conventions were converted.\n"
      "\n"
      "Examples:\n"
      "  pathcast import shot.glb -o paths/shot.yaml --camera Camera\n"
      "  pathcast import camera_path.json -o paths/ns.yaml --up z\n"
      "\n"
      "Exit status: 0 ok, 64 bad command line, 65 malformed input, 66 input missing, 73 cannot write.\n");
}

}  // namespace

const DefineCommand kDefineImport = define_command<ImportCliOptions, define_import, run_import>;

}  // namespace pathcast::app
