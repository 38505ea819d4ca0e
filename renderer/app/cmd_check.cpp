// `pathcast check SCENE PATH [--clearance D] [--fps N] [--json]`
// (docs/check.md): collisions of the camera centre's continuous position
// curve with the scene's surfaces, and its clearance. Exit 0 when clear,
// 1 when it collides or comes closer than D (like diff), 64/65/66 as usual.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "app/check_gate.h"
#include "app/check_report.h"
#include "app/commands.h"
#include "app/method_list.h"
#include "app/render_options.h"
#include "base/error.h"
#include "check/path_check.h"
#include "io/diagnostics.h"
#include "io/path_loader.h"
#include "io/scene_loader.h"

namespace pathcast::app {
namespace {

struct CheckCommandOptions {
  std::string scene, path;
  double clearance = 0.0, fps = 0.0;
  bool json = false;
  RenderOptions r;  // --position only
  CLI::Option *clearance_opt = nullptr, *fps_opt = nullptr;
};

int run_check(const CheckCommandOptions& o) {
  // 1. The command line alone (64).
  const bool clearance_given = o.clearance_opt->count() > 0;
  if (clearance_given && !(o.clearance > 0.0 && std::isfinite(o.clearance)))
    throw_usage_error("--clearance: expected a positive distance in scene units, found " +
                      std::to_string(o.clearance));
  if (o.fps_opt->count() > 0 && !(o.fps > 0.0 && o.fps <= 1000.0))
    throw_usage_error("--fps: expected a frame rate above 0 and at most 1000, found " +
                      std::to_string(o.fps));
  const auto position = position_option(o.r);

  // 2. The files (65, 66).
  io::Diagnostics diagnostics;
  const scene::SceneDescription description = io::load_scene(o.scene, diagnostics);
  const path::PathSpec spec = io::load_camera_path(o.path, diagnostics);
  diagnostics.print(stderr);
  check_position_on_loop(position.value_or(spec.position), spec.loop, o.path);
  const path::CameraPath camera(spec, spec.orientation, position.value_or(spec.position));

  // 3. The scene and the check.
  const render::EmbreeScene scene(description);
  check::CheckOptions options;
  options.clearance = clearance_given ? o.clearance : check::default_clearance(scene);
  options.fps = o.fps_opt->count() > 0 ? o.fps : camera.fps();
  const check::CheckReport report = check::check_path(scene, camera, options);
  if (o.json)
    std::fprintf(stdout, "%s\n", check_json(report).dump(2).c_str());
  else
    print_check_table(stdout, report, o.scene + " x " + o.path);
  if (std::fflush(stdout) != 0) return static_cast<int>(ExitCode::CantCreate);
  return report.passed() ? 0 : kCheckFailed;
}

void define_check(CLI::App* sub, CheckCommandOptions& o) {
  add_scene_and_path_arguments(*sub, o.scene, o.path);
  o.clearance_opt = sub->add_option("--clearance", o.clearance,
                                    "the clearance D in scene units: closer than this to a surface fails "
                                    "(default: 1% of the scene's bounding-box diagonal)");
  o.fps_opt =
      sub->add_option("--fps", o.fps, "frame rate of the reported frame numbers (default: the path's)");
  sub->add_option("--position", o.r.position,
                  "position interpolation: linear, bezier or lagrange (default: the path file's)");
  sub->add_flag("--json", o.json, "print the findings as one JSON document instead of a table");
  sub->footer(
      "Checks the camera centre's continuous curve, not only its frames: every crossing of a surface\n"
      "(time, nearest frame, position, object), the minimum distance to the nearest surface, and every\n"
      "stretch [t0, t1] closer than the clearance. See docs/check.md.\n"
      "\n"
      "Example:\n"
      "  pathcast check scenes/atrium.yaml paths/atrium.yaml --clearance 0.3\n"
      "\n"
      "Exit status: 0 clear, 1 a collision or a stretch closer than the clearance, 64 bad command line,\n"
      "65 bad scene/path data, 66 input file missing.\n");
}

}  // namespace

const DefineCommand kDefineCheck = define_command<CheckCommandOptions, define_check, run_check>;

}  // namespace pathcast::app
