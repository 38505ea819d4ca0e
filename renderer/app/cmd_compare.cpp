// pathcast compare SCENE PATH -o DIR [--methods slerp,squad] [render options]
// (docs/motion.md#smoothness-metrics, docs/outputs.md, docs/cli.md): one camera path rendered with two or
// more orientation methods, composed side by side over a live |ω(t)| graph into DIR/compare.mp4, with plots
// and the metrics (app/comparison.h).
//
// As in `render`, everything a user can get wrong is checked before the
// scene is built or a file written: the command line (64), the files
// (65/66), the frames (64), the output directory (73).

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "app/check_gate.h"
#include "app/commands.h"
#include "app/comparison.h"
#include "app/frame_selection.h"
#include "app/interrupt.h"
#include "app/invocation.h"
#include "app/method_list.h"
#include "app/render_options.h"
#include "app/run_support.h"
#include "base/error.h"
#include "io/diagnostics.h"
#include "io/path_loader.h"
#include "io/scene_loader.h"

namespace pathcast::app {

namespace {

struct CompareOptions {
  std::string scene, path, dir, methods;
  RenderOptions r;
  CheckGate check;
};

int run_compare(const CompareOptions& o) {
  const RenderOptions& r = o.r;
  // 1. The command line alone (64).
  const auto methods = parse_comparison_methods(o.methods);
  if (!r.orientation.empty())
    throw_usage_error("--orientation: compare renders every method of --methods (e.g. --methods " +
                      r.orientation + ",squad)");
  const int threads = threads_option(r);
  const auto position = position_option(r);
  const VideoChoice video = video_option(r);  // the video is compare.mp4, or compare.mov for prores
  validate_check_options(o.check);

  // 2. The input files (65, 66).
  io::Diagnostics diagnostics;
  const scene::SceneDescription description = io::load_scene(o.scene, diagnostics);
  const path::PathSpec spec = io::load_camera_path(o.path, diagnostics);
  diagnostics.print(stderr);

  ComparisonRequest request;
  request.spec = spec;
  request.path_name = o.path;
  request.scene_name = o.scene;
  request.command_line = invocation();
  request.methods = methods;
  request.position = position.value_or(spec.position);
  request.settings = apply_image_options(r, description.render);
  request.dir = o.dir;
  request.force = r.force;
  request.progress = r.quiet ? ProgressMode::Quiet : ProgressMode::Auto;
  request.video_codec = video.codec.value_or(output::VideoCodec::H264);
  request.crf = video.crf;
  // Before the first CameraPath: lagrange on a loop is a usage error, not a bug (exit 70).
  check_position_on_loop(request.position, spec.loop, o.path);
  const path::CameraPath probe(spec, methods.front(), request.position);
  if (auto range = frames_option(r)) request.frames = parse_frame_range(*range, probe.frame_count());
  const ComparisonJob job(std::move(request));  // 64, 73

  // 3. The scene, built once for every method.
  const StopOnSignals stop;
  const auto limit = thread_limit(threads);
  const render::EmbreeScene scene(description);
  // --check: every method shares the position curve, so one check covers them.
  if (o.check.enabled && !passes_check(o.check, scene, probe, o.scene + " x " + o.path)) return kCheckFailed;
  warn_dropped_triangles(o.scene, scene);
  const ComparisonResult result = job.run(scene);
  if (result.stop_signal != 0) {
    std::fprintf(stderr,
                 "pathcast compare: interrupted after %d frames; run the same command again to resume\n",
                 result.rendered);
    return StopOnSignals::exit_status(result.stop_signal);
  }
  if (!r.quiet)
    std::fprintf(stderr, "pathcast compare: %d frames rendered, %d composed in %.1fs; video %s\n",
                 result.rendered, result.composed, result.seconds, result.video.c_str());
  return std::fflush(stdout) == 0 ? 0 : static_cast<int>(ExitCode::CantCreate);
}

void define_compare(CLI::App* sub, CompareOptions& o) {
  add_scene_and_path_arguments(*sub, o.scene, o.path);
  sub->add_option("-o,--output", o.dir, "output directory")->required();
  sub->add_option("--methods", o.methods,
                  "orientation methods to compare, comma-separated, two or more (default slerp,squad)");
  add_image_options(*sub, o.r);
  // --methods chooses the orientations; --orientation stays accepted only to
  // say so (a usage error pointing at --methods), hidden from the help.
  sub->get_option("--orientation")->group("");
  // Of the frame options only those that make sense for one composed video.
  RenderOptions& r = o.r;
  r.frames_opt = sub->add_option("--frames", r.frames,
                                 "frames to render and compose, 0-based: 0-99, 0-99:2, 0..9, 3,7,12 "
                                 "(default: all; the video then holds only these)");
  r.threads_opt = sub->add_option("--threads", r.threads, "ray-casting threads (default: all cores)");
  sub->add_flag("--force", r.force, "re-render and re-compose frames whose files already exist");
  sub->add_flag("--quiet,-q", r.quiet, "no progress output");
  add_video_options(*sub, r);
  add_check_options(*sub, o.check);
  sub->footer(
      "Writes into DIR: compare.mp4 (compare.mov with --video-codec prores; the methods side by side over a "
      "graph of the angular speed\n"
      "|w(t)| with a cursor at the current frame), compare/frame_####.png (its frames),\n"
      "<method>/frame_####.png (each method's frames), angular_speed.svg/.png, angular_accel.svg/.png,\n"
      "path_topdown.svg/.png, metrics.json and report.html (one page with the video, the plots and\n"
      "the metrics: open it in a browser); prints the metrics table. Every method uses the same\n"
      "position interpolation (--position, default the path file's), so only the orientation differs.\n"
      "Complete frames are skipped, so an interrupted run resumes; --force re-renders.\n"
      "\n"
      "Example:\n"
      "  pathcast compare scenes/atrium.yaml paths/atrium.yaml -o out/compare --width 480 --height 270\n"
      "\n"
      "Exit status: 0 ok, 1 --check found the path not clear (nothing written), 64 bad command line,\n"
      "65 bad scene/path data, 66 input file missing, 73 output cannot be written, 130/143 interrupted.\n");
}

}  // namespace

const DefineCommand kDefineCompare = define_command<CompareOptions, define_compare, run_compare>;

}  // namespace pathcast::app
