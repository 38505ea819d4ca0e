#include "app/comparison.h"

#include <tbb/parallel_for.h>

#include <atomic>
#include <chrono>
#include <set>
#include <string>

#include "app/compare_report.h"
#include "app/interrupt.h"
#include "app/method_list.h"
#include "app/metrics_table.h"
#include "base/error.h"
#include "image/image_file.h"
#include "image/image_module.h"
#include "output/atomic_file.h"
#include "output/video.h"
#include "path/metrics.h"
#include "plot/compose_frame.h"
#include "plot/plot_output.h"
#include "plot/plot_raster.h"

namespace pathcast::app {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string method_name(path::OrientationMethod m) { return std::string(path::to_string(m)); }

// A method's frame, read back exactly as written (8-bit sRGB RGB) by the
// image module, so the composed panel is the method's frame bit for bit
// outside its label box.
image::Raster read_panel(const fs::path& file, int width, int height) {
  std::string why;
  const auto in = image::ImageFile::open(file.string(), PC_OPEN_READER, &why);
  if (!in) throw Error(ExitCode::NoInput, "cannot read frame " + file.string() + ": " + why);
  const image::ImageInfo& spec = in->info();
  if (spec.width != width || spec.height != height || spec.channels < 3)
    throw Error(ExitCode::DataError, file.string() + ": expected a " + std::to_string(width) + "x" +
                                         std::to_string(height) + " RGB frame, found " +
                                         std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                                         " with " + std::to_string(spec.channels) +
                                         " channels (left by another run? --force re-renders)");
  image::Raster buf(width, height, 3, image::PixelType::UInt8);
  std::vector<std::uint8_t> pixels;
  if (!in->read_u8(0, 3, pixels, &why))
    throw Error(ExitCode::NoInput, "cannot read frame " + file.string() + ": " + why);
  std::copy(pixels.begin(), pixels.end(), buf.data());
  return buf;
}

// Resume must not mix sizes: a complete frame left by a run at another size
// would be skipped and then fail to compose. One header per method tells.
void check_complete_frames_fit(const RenderRequest& render, const FramePlan& plan) {
  if (plan.complete.empty()) return;
  const fs::path file = render.output->video_source(plan.complete.front());
  const auto in = image::ImageFile::open(file.string(), PC_OPEN_READER, nullptr);
  if (!in) return;  // unreadable: composing reports it with the reason
  if (in->info().width != render.settings.width || in->info().height != render.settings.height)
    throw_usage_error(file.string() + " is " + std::to_string(in->info().width) + "x" +
                      std::to_string(in->info().height) + ", but this comparison renders " +
                      std::to_string(render.settings.width) + "x" + std::to_string(render.settings.height) +
                      ": use --force to re-render, or another output directory");
}

output::MetricsReport measure(const ComparisonRequest& request, const std::vector<RenderRequest>& renders) {
  output::MetricsReport report;
  report.path = request.path_name;
  const path::CameraPath& first = renders.front().camera;
  report.duration = first.end_time() - first.start_time();
  report.keys = static_cast<int>(request.spec.keys.size());
  for (const RenderRequest& r : renders) report.orientation.push_back(path::orientation_metrics(r.camera));
  // One position method for all: its metrics once.
  report.position.push_back(path::position_metrics(first));
  return report;
}

void write_metrics_json(const output::MetricsReport& report, const path::CameraPath& camera,
                        const fs::path& file) {
  nlohmann::ordered_json doc = output::to_json(report);
  doc["key_times"] = path::interior_key_times(camera);  // the times of omega_jumps / velocity_jumps
  const std::string text = doc.dump(2) + "\n";
  output::write_file_atomically(file, {reinterpret_cast<const unsigned char*>(text.data()), text.size()});
}

}  // namespace

std::vector<path::OrientationMethod> default_comparison_methods() {
  return {path::OrientationMethod::Slerp, path::OrientationMethod::Squad};
}

std::vector<path::OrientationMethod> parse_comparison_methods(const std::string& text) {
  if (text.empty()) return default_comparison_methods();
  auto methods = parse_orientation_list("--methods", text);
  if (methods.size() < 2)
    throw_usage_error("--methods: expected two or more different orientation methods to compare, found '" +
                      text + "' (valid: slerp, squad, squad-uniform; e.g. --methods slerp,squad)");
  return methods;
}

ComparisonJob::ComparisonJob(ComparisonRequest request)
    : request_(std::move(request)), composed_((request_.dir / "compare" / "frame_####.png").string()) {
  const ComparisonRequest& r = request_;
  std::set<path::OrientationMethod> distinct(r.methods.begin(), r.methods.end());
  if (r.methods.size() < 2 || distinct.size() != r.methods.size())
    throw_usage_error("--methods: expected two or more different orientation methods to compare");
  check_position_on_loop(r.position, r.spec.loop, r.path_name);
  for (path::OrientationMethod m : r.methods) {
    path::CameraPath camera(r.spec, m, r.position);
    std::vector<int> frames = r.frames.empty() ? all_frames(camera) : r.frames;
    for (int k : frames)
      if (k < 0 || k >= camera.frame_count())
        throw_usage_error("frame " + std::to_string(k) + " is outside the path's frames 0-" +
                          std::to_string(camera.frame_count() - 1));
    renders_.push_back(
        RenderRequest{std::move(camera), r.settings, std::move(frames),
                      output::OutputPattern((r.dir / method_name(m) / "frame_####.png").string()), r.force,
                      std::nullopt, r.progress});
    check_outputs_writable(renders_.back());
  }
  // The composed frames and the video, checked like any render output.
  check_outputs_writable(RenderRequest{renders_.front().camera, r.settings, renders_.front().frames,
                                       composed_, false, comparison_video(r.dir, r.video_codec), r.progress,
                                       output::ExrCompression::Zip, r.video_codec, r.crf});
}

fs::path comparison_video(const fs::path& dir, output::VideoCodec codec) {
  return dir / (codec == output::VideoCodec::ProRes ? "compare.mov" : "compare.mp4");
}

fs::path ComparisonJob::composed_frame(int frame) const {
  return composed_.path(frame, output::ImageFormat::Png);
}

ComparisonResult ComparisonJob::run(const render::EmbreeScene& scene) const {
  const auto start = Clock::now();
  ComparisonResult result;
  const auto stopped = [&] {
    result.seconds = seconds_since(start);
    return result;
  };
  const std::vector<plot::NamedPath> named = write_numbers_and_plots(result);
  std::set<int> fresh;
  if (!render_methods(scene, named, fresh, result)) return stopped();
  const plot::ComparisonComposer composer(named, request_.settings.width, request_.settings.height);
  std::vector<fs::path> finals;
  if (!compose_frames(composer, fresh, finals, result)) return stopped();
  write_video_and_report(composer, named, finals, result);
  if (request_.table) {
    print_metrics_table(request_.table, result.metrics,
                        key_labels(renders_.front().camera, result.metrics.keys));
    std::fflush(request_.table);
  }
  result.seconds = seconds_since(start);
  return result;
}

// 1. The numbers and the plots first: cheap, and there even if the render is stopped.
std::vector<plot::NamedPath> ComparisonJob::write_numbers_and_plots(ComparisonResult& result) const {
  const ComparisonRequest& r = request_;
  result.metrics = measure(r, renders_);
  std::vector<plot::NamedPath> named;
  for (std::size_t i = 0; i < renders_.size(); ++i)
    named.push_back({method_name(r.methods[i]), renders_[i].camera});
  write_metrics_json(result.metrics, renders_.front().camera, r.dir / "metrics.json");
  plot::write_angular_speed_plot(named, r.dir / "angular_speed");
  plot::write_angular_accel_plot(named, r.dir / "angular_accel");
  plot::write_topdown_plot(named, r.dir / "path_topdown");
  return named;
}

// 2. Each method's frames (resumable). `fresh` collects the frames rendered
//    now: a composed frame is redone when any of its panels is fresh.
bool ComparisonJob::render_methods(const render::EmbreeScene& scene,
                                   const std::vector<plot::NamedPath>& named, std::set<int>& fresh,
                                   ComparisonResult& result) const {
  const bool quiet = request_.progress == ProgressMode::Quiet;
  for (std::size_t i = 0; i < renders_.size(); ++i) {
    const RenderRequest& render = renders_[i];
    const FramePlan plan = plan_frames(render);
    check_complete_frames_fit(render, plan);
    remove_stale_temporaries(render);
    if (!quiet)
      std::fprintf(stderr, "pathcast compare: %s: %zu frames to render at %dx%d%s\n", named[i].name.c_str(),
                   plan.to_render.size(), render.settings.width, render.settings.height,
                   plan.complete.empty()
                       ? ""
                       : (", " + std::to_string(plan.complete.size()) + " complete (skipped)").c_str());
    const JobResult job = plan.to_render.empty() ? JobResult{} : render_frames(scene, render, plan);
    result.rendered += job.rendered;
    fresh.insert(plan.to_render.begin(), plan.to_render.begin() + job.rendered);
    if (job.stop_signal != 0 || StopOnSignals::requested() != 0) {
      remove_stale_temporaries(render);
      result.stop_signal = job.stop_signal != 0 ? job.stop_signal : StopOnSignals::requested();
      return false;
    }
  }
  return true;
}

// 3. Composition, on all cores (compose() is const and stateless). `finals`
//    gets every composed frame's file, in frame order, for the video.
bool ComparisonJob::compose_frames(const plot::ComparisonComposer& composer, const std::set<int>& fresh,
                                   std::vector<fs::path>& finals, ComparisonResult& result) const {
  const ComparisonRequest& r = request_;
  std::vector<int> to_compose;
  for (int k : renders_.front().frames) {
    finals.push_back(composed_frame(k));
    if (r.force || fresh.count(k) || !output::final_exists(composed_frame(k))) to_compose.push_back(k);
  }
  output::remove_stale_temporaries(finals);
  if (r.progress != ProgressMode::Quiet)
    std::fprintf(stderr, "pathcast compare: composing %zu frames of %dx%d\n", to_compose.size(),
                 composer.width(), composer.height());
  std::atomic<int> composed{0};
  {
    Progress progress(static_cast<int>(to_compose.size()), r.progress);
    tbb::parallel_for(std::size_t{0}, to_compose.size(), [&](std::size_t i) {
      if (StopOnSignals::requested() != 0) return;
      const int k = to_compose[i];
      const auto t0 = Clock::now();
      std::vector<image::Raster> panels;
      std::vector<const image::Raster*> pointers;
      panels.reserve(renders_.size());
      for (const RenderRequest& render : renders_)
        panels.push_back(read_panel(render.output->video_source(k), r.settings.width, r.settings.height));
      for (const image::Raster& p : panels) pointers.push_back(&p);
      const image::Raster frame = composer.compose(pointers, renders_.front().camera.frame_time(k));
      const double compose_seconds = seconds_since(t0);
      const auto t1 = Clock::now();
      output::write_file_atomically(composed_frame(k), plot::encode_png(frame));
      progress.frame_done(compose_seconds, seconds_since(t1));
      ++composed;
    });
  }
  result.composed = composed.load();
  if (StopOnSignals::requested() != 0) {
    output::remove_stale_temporaries(finals);
    result.stop_signal = StopOnSignals::requested();
    return false;
  }
  return true;
}

// 4. The video, at the path's frame rate; 5. the page that shows it all,
//    once the video it plays exists.
void ComparisonJob::write_video_and_report(const plot::ComparisonComposer& composer,
                                           const std::vector<plot::NamedPath>& named,
                                           const std::vector<fs::path>& finals,
                                           ComparisonResult& result) const {
  const ComparisonRequest& r = request_;
  result.video = comparison_video(r.dir, r.video_codec);
  output::VideoSettings video;
  video.fps = renders_.front().camera.fps();
  video.codec = r.video_codec;
  video.crf = r.crf;
  {
    Progress progress(static_cast<int>(finals.size()), r.progress);
    video.progress = [&progress](int, int) { progress.encoded_frame(); };
    output::encode_video(finals, result.video, video);
  }
  CompareReport report;
  report.scene_name = r.scene_name;
  report.path_name = r.path_name;
  report.command_line = r.command_line;
  report.methods = named;
  report.metrics = result.metrics;
  report.frames = static_cast<int>(finals.size());
  report.fps = video.fps;
  report.video_width = composer.width();
  report.video_height = composer.height();
  write_compare_report(report, r.dir);
}

ComparisonResult run_comparison(const render::EmbreeScene& scene, ComparisonRequest request) {
  return ComparisonJob(std::move(request)).run(scene);
}

}  // namespace pathcast::app
