// pathcast render SCENE PATH -o PATTERN: every frame of a camera path ray
// cast on a scene and written as EXR and/or PNG, optionally encoded to a
// video (docs/outputs.md, docs/cli.md).
//
// Everything a user can get wrong is checked before anything expensive
// happens or any file is written: the command line (64), the path and scene
// files (65/66), the output pattern and the frame selection (64), the output
// directories (73). Then the Embree scene is built once and the frames are
// rendered in order (render_job.h). Resume is the default.

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "app/check_gate.h"
#include "app/commands.h"
#include "app/frame_selection.h"
#include "app/interrupt.h"
#include "app/method_list.h"
#include "app/render_job.h"
#include "app/render_options.h"
#include "app/run_support.h"
#include "base/error.h"
#include "io/diagnostics.h"
#include "io/path_loader.h"
#include "io/scene_loader.h"

namespace pathcast::app {

namespace {

struct RenderCommandOptions {
  std::string scene, path, output;
  RenderOptions r;
  CheckGate check;
  CLI::Option* output_opt = nullptr;
};

// The camera path with the methods asked for on the command line.
path::CameraPath make_camera(const path::PathSpec& spec, const std::string& file,
                             std::optional<path::OrientationMethod> orientation,
                             std::optional<path::PositionMethod> position) {
  if (position) check_position_on_loop(*position, spec.loop, file);
  return path::CameraPath(spec, orientation.value_or(spec.orientation), position.value_or(spec.position));
}

// Step 1: what the command line alone decides (exit 64), before any file is read.
struct CommandLine {
  int threads = 0;
  std::optional<path::OrientationMethod> orientation;
  std::optional<path::PositionMethod> position;
  output::ExrCompression exr_compression = output::ExrCompression::Zip;
  VideoChoice video;
  output::VideoCodec codec = output::VideoCodec::H264;
  std::optional<output::OutputPattern> pattern;  // none with --no-output
};

CommandLine read_command_line(const RenderCommandOptions& o) {
  const RenderOptions& r = o.r;
  CommandLine line;
  line.threads = threads_option(r);
  line.orientation = orientation_option(r);
  line.position = position_option(r);
  line.exr_compression = exr_compression_option(r);
  apply_image_options(r, scene::RenderSettings{});  // --width … --aovs, before any file is read
  const bool has_output = o.output_opt->count() > 0;
  if (r.no_output && has_output)
    throw_usage_error("-o and --no-output: give one (--no-output writes nothing)");
  if (!r.no_output && !has_output)
    throw_usage_error(
        "missing -o PATTERN (e.g. -o out/frame_####.exr), or --no-output to discard the frames");
  if (r.no_output && (r.png || r.exr))
    throw_usage_error("--png/--exr add output files; --no-output writes none");
  if (r.no_output && !r.video.empty())
    throw_usage_error("--video encodes the frame files; --no-output writes none");
  line.video = video_option(r);
  line.codec = line.video.codec.value_or(output::VideoCodec::H264);
  if (r.video.empty() && (line.video.codec || line.video.crf))
    throw_usage_error(std::string(line.video.codec ? "--video-codec" : "--crf") +
                      " sets how the video is encoded: give --video FILE too");
  if (!r.video.empty())
    if (auto problem = output::container_problem(line.codec, r.video, "--video")) throw_usage_error(*problem);
  if (!r.no_output) line.pattern.emplace(o.output, r.png, r.exr);
  validate_check_options(o.check);
  return line;
}

// --video encodes every frame of the path, so this run must render them all (64).
void check_video_frames(const RenderOptions& r, const FrameSelection& selection, int frame_count) {
  if (r.video.empty()) return;
  if (selection.shard.count > 1)
    throw_usage_error(
        "--video encodes every frame of the path, but this run renders shard " +
        std::to_string(selection.shard.index) + "/" + std::to_string(selection.shard.count) + " (from " +
        selection.shard.source +
        "); render the shards without --video, then run once more with --video (complete frames "
        "are skipped)");
  if (static_cast<int>(selection.frames.size()) != frame_count)
    throw_usage_error("--video encodes every frame of the path, but --frames selects " +
                      std::to_string(selection.frames.size()) + " of its " + std::to_string(frame_count) +
                      " frames");
}

// Steps 4 and 5: resume (skip what is complete, clean what an interrupted
// run left), then the scene, built once (`scene` holds it if --check
// built it), and the frames and the video. Returns the exit status.
int render_remaining(const RenderCommandOptions& o, const RenderRequest& request,
                     const scene::SceneDescription& description, std::optional<render::EmbreeScene>& scene) {
  const bool quiet = o.r.quiet;
  const StopOnSignals stop;
  const FramePlan plan = plan_frames(request);
  remove_stale_temporaries(request);
  if (!quiet && !plan.complete.empty())
    std::fprintf(stderr, "pathcast: %zu of %zu frames already complete, skipped (--force re-renders them)\n",
                 plan.complete.size(), request.frames.size());

  JobResult result;
  if (!plan.to_render.empty()) {
    if (!scene) scene.emplace(description);
    warn_dropped_triangles(o.scene, *scene);
    result = render_frames(*scene, request, plan);
  }
  if (result.stop_signal != 0 || StopOnSignals::requested() != 0) {
    const int sig = result.stop_signal != 0 ? result.stop_signal : StopOnSignals::requested();
    remove_stale_temporaries(request);
    std::fprintf(stderr,
                 "pathcast: interrupted: %d of %zu frames rendered; run the same command again to resume\n",
                 result.rendered, plan.to_render.size());
    return StopOnSignals::exit_status(sig);
  }
  encode_job_video(request);
  if (!quiet)
    std::fprintf(stderr, "pathcast: rendered %d frame%s in %.2fs%s%s\n", result.rendered,
                 result.rendered == 1 ? "" : "s", result.seconds, request.video ? ", video " : "",
                 request.video ? request.video->c_str() : "");
  return 0;
}

int run_render(const RenderCommandOptions& o) {
  const RenderOptions& r = o.r;
  // 1. The command line alone (exit 64), before any file is read.
  const CommandLine line = read_command_line(o);

  // 2. The input files (65, 66).
  io::Diagnostics diagnostics;
  const scene::SceneDescription description = io::load_scene(o.scene, diagnostics);
  const path::PathSpec spec = io::load_camera_path(o.path, diagnostics);
  diagnostics.print(stderr);
  const path::CameraPath camera = make_camera(spec, o.path, line.orientation, line.position);
  const scene::RenderSettings settings = apply_image_options(r, description.render);

  // 3. Which frames, into which files (64, 73).
  const FrameSelection selection =
      select_frames(frames_option(r), shard_option(r), scheduler_environment(), camera.frame_count());
  if (line.pattern) line.pattern->check_frame_count(selection.frames.size());
  check_video_frames(r, selection, camera.frame_count());
  const RenderRequest request{camera,
                              settings,
                              selection.frames,
                              line.pattern,
                              r.force,
                              r.video.empty() ? std::nullopt : std::optional<std::filesystem::path>(r.video),
                              r.quiet ? ProgressMode::Quiet : ProgressMode::Auto,
                              line.exr_compression,
                              line.codec,
                              line.video.crf};
  check_outputs_writable(request);

  // --check: the path against the scene before anything is written (exit 1).
  const auto limit = thread_limit(line.threads);
  std::optional<render::EmbreeScene> scene;
  if (o.check.enabled) {
    scene.emplace(description);
    if (!passes_check(o.check, *scene, camera, o.scene + " x " + o.path)) return kCheckFailed;
  }
  return render_remaining(o, request, description, scene);
}

void define_render(CLI::App* sub, RenderCommandOptions& o) {
  add_scene_and_path_arguments(*sub, o.scene, o.path);
  o.output_opt =
      sub->add_option("-o,--output", o.output,
                      "output pattern, e.g. out/frame_####.exr (# = one digit of the frame number; "
                      "%04d also works; the extension picks EXR or PNG)");
  add_image_options(*sub, o.r);
  add_frame_options(*sub, o.r);
  sub->add_option("--video", o.r.video,
                  "also encode every frame into this video (via ffmpeg; H.264 unless --video-codec)");
  add_video_options(*sub, o.r);
  add_check_options(*sub, o.check);
  sub->footer(
      "Frames are numbered from 0 (frame k shows time t0 + k/fps). A frame whose files all exist is\n"
      "complete and skipped, so an interrupted run resumes where it stopped; --force re-renders.\n"
      "SIGINT/SIGTERM stop after the current frame (exit 130/143).\n"
      "\n"
      "Examples:\n"
      "  pathcast render scenes/atrium.yaml paths/atrium.yaml -o out/atrium/frame_####.png --video "
      "out/atrium.mp4\n"
      "  pathcast render scenes/primitives.yaml paths/orbit.yaml -o out/orbit/frame_####.exr --png --frames "
      "0-9\n"
      "  pathcast render scenes/bunny.yaml paths/orbit.yaml -o out/f_####.exr --shard 0/4   (one of 4 "
      "machines)\n"
      "\n"
      "Exit status: 0 ok, 1 --check found the path not clear (nothing written), 64 bad command line,\n"
      "65 bad scene/path data, 66 input file missing, 73 output cannot be written, 130/143 interrupted.\n");
}

}  // namespace

const DefineCommand kDefineRender = define_command<RenderCommandOptions, define_render, run_render>;

}  // namespace pathcast::app
