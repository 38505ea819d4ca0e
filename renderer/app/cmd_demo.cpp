// pathcast demo [-o DIR]: the README's first command. The embedded atrium
// and flythrough (demo_assets.h) rendered as DIR/frame_####.png and encoded
// to DIR/demo.mp4 — no input files, well under a minute on two cores at the
// default 640×360 (docs/cli.md) — then the Slerp-vs-Squad comparison of the same
// path at half size per panel into DIR/compare/ (app/comparison.h).

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "app/commands.h"
#include "app/comparison.h"
#include "app/demo_assets.h"
#include "app/interrupt.h"
#include "app/invocation.h"
#include "app/render_job.h"
#include "app/run_support.h"
#include "base/error.h"
#include "io/diagnostics.h"
#include "io/path_loader.h"
#include "io/scene_loader.h"

namespace pathcast::app {

namespace {

struct DemoOptions {
  std::string dir = "out/demo";
  int width = 640, height = 360, threads = 0;
  bool quiet = false;
  CLI::Option* threads_opt = nullptr;
};

int run_demo(const DemoOptions& o) {
  if (o.width < 2 || o.width > io::kMaxImageSide || o.height < 2 || o.height > io::kMaxImageSide)
    throw_usage_error("--width/--height: expected 2 to " + std::to_string(io::kMaxImageSide) +
                      " pixels, found " + std::to_string(o.width) + "x" + std::to_string(o.height));
  if (o.threads_opt->count() && o.threads < 1)
    throw_usage_error("--threads: expected a number of threads >= 1, found " + std::to_string(o.threads));

  // The embedded files are checked by the same loaders as any user file.
  io::Diagnostics diagnostics;
  const scene::SceneDescription description = io::parse_scene(demo_scene_yaml(), kDemoSceneName, diagnostics);
  const path::PathSpec spec = io::parse_camera_path(demo_path_yaml(), kDemoPathName, diagnostics);
  diagnostics.print(stderr);
  const path::CameraPath camera(spec);

  scene::RenderSettings settings = description.render;
  settings.width = o.width;
  settings.height = o.height;
  const std::filesystem::path dir(o.dir);
  // The demo always renders afresh: a run at another size must not reuse old frames.
  RenderRequest request{camera,
                        settings,
                        all_frames(camera),
                        output::OutputPattern((dir / "frame_####.png").string()),
                        /*force=*/true,
                        dir / "demo.mp4",
                        o.quiet ? ProgressMode::Quiet : ProgressMode::Auto};
  check_outputs_writable(request);
  const StopOnSignals stop;
  remove_stale_temporaries(request);

  const auto limit = thread_limit(o.threads);
  if (!o.quiet)
    std::fprintf(stderr, "pathcast demo: %s with %s, %d frames at %dx%d into %s\n", kDemoSceneName,
                 kDemoPathName, camera.frame_count(), o.width, o.height, dir.c_str());
  const render::EmbreeScene scene(description);
  const JobResult result = render_frames(scene, request, plan_frames(request));
  if (result.stop_signal != 0) {
    remove_stale_temporaries(request);
    std::fprintf(stderr, "pathcast demo: interrupted after %d frames\n", result.rendered);
    return StopOnSignals::exit_status(result.stop_signal);
  }
  encode_job_video(request);

  // The Slerp-vs-Squad comparison of the same path on the same
  // `scene`, into DIR/compare/, at half the demo's size per panel.
  ComparisonRequest comparison;
  comparison.spec = spec;
  comparison.path_name = kDemoPathName;
  comparison.scene_name = kDemoSceneName;
  comparison.command_line = invocation();
  comparison.methods = default_comparison_methods();
  comparison.position = spec.position;
  comparison.settings = settings;
  comparison.settings.width = std::max(32, o.width / 2);
  comparison.settings.height = std::max(18, o.height / 2);
  comparison.dir = dir / "compare";
  comparison.force = true;
  comparison.progress = request.progress;
  const ComparisonResult compared = run_comparison(scene, std::move(comparison));
  if (compared.stop_signal != 0) {
    std::fprintf(stderr, "pathcast demo: interrupted during the comparison\n");
    return StopOnSignals::exit_status(compared.stop_signal);
  }

  if (!o.quiet)
    std::fprintf(stderr,
                 "pathcast demo: %d frames in %.1fs (render %.1fs); video %s; comparison %s in %.1fs\n",
                 result.rendered, result.seconds, result.render_seconds, request.video->c_str(),
                 compared.video.c_str(), compared.seconds);
  return 0;
}

void define_demo(CLI::App* sub, DemoOptions& o) {
  sub->add_option("-o,--output", o.dir, "output directory (default out/demo)");
  sub->add_option("--width", o.width, "image width in pixels (default 640)");
  sub->add_option("--height", o.height, "image height in pixels (default 360)");
  o.threads_opt = sub->add_option("--threads", o.threads, "ray-casting threads (default: all cores)");
  sub->add_flag("--quiet,-q", o.quiet, "no progress output");
  sub->footer(
      "Writes DIR/frame_0000.png ... and DIR/demo.mp4, then the Slerp-vs-Squad comparison at half\n"
      "size per panel into DIR/compare/ (compare.mp4, plots, metrics.json; see `pathcast compare`).\n"
      "The scene and path are the same as\n"
      "scenes/atrium.yaml and paths/atrium.yaml: render them yourself with, e.g.,\n"
      "  pathcast render scenes/atrium.yaml paths/atrium.yaml -o out/atrium/frame_####.exr --png\n");
}

}  // namespace

const DefineCommand kDefineDemo = define_command<DemoOptions, define_demo, run_demo>;

}  // namespace pathcast::app
