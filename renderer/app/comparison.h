// A comparison job (docs/motion.md#smoothness-metrics, docs/outputs.md, docs/cli.md): the same camera path
// rendered with two or more orientation methods — one position method for all, so only the orientation
// differs — then composed side by side over a graph strip of |ω(t)|, and measured. Shared by `pathcast
// compare` and `pathcast demo`. Into DIR it writes:
//   DIR/<method>/frame_####.png   each method's frames (resumable, atomic)
//   DIR/compare/frame_####.png    the composed frames (atomic)
//   DIR/compare.mp4               the composed frames as H.264 at the path's fps (another
//                                 codec if asked; compare.mov for prores)
//   DIR/angular_speed.{svg,png}, DIR/angular_accel.{svg,png}, DIR/path_topdown.{svg,png}
//   DIR/metrics.json              the metrics document, one entry per method,
//                                 plus "key_times" (the times of the jump lists)
//   DIR/report.html               one page with all of it (app/compare_report.h)
// and prints the metrics table (app/metrics_table.h) to stdout.
//
// Use: construct a ComparisonJob (validates everything a user can get wrong:
// 64, 73; writes nothing), build the scene once, then run(scene).
#pragma once

#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/progress.h"
#include "app/render_job.h"
#include "output/metrics_json.h"
#include "path/keyframes.h"
#include "render/embree_scene.h"
#include "scene/scene.h"

namespace pathcast::plot {
class ComparisonComposer;
struct NamedPath;
}  // namespace pathcast::plot

namespace pathcast::app {

struct ComparisonRequest {
  path::PathSpec spec;                           // a valid path (as the loaders give it)
  std::string path_name;                         // the path file as named by the user (metrics.json "path")
  std::string scene_name;                        // the scene as named by the user (report.html)
  std::string command_line;                      // the command that made it, shell-quoted (report.html)
  std::vector<path::OrientationMethod> methods;  // two or more, distinct; one panel each, in order
  path::PositionMethod position = path::PositionMethod::Bezier;  // the same for every method
  scene::RenderSettings settings;  // panel size = settings.width × settings.height
  std::vector<int> frames;         // ascending frame numbers; empty: every frame of the path
  std::filesystem::path dir;
  bool force = false;                          // re-render and re-compose frames complete on disk
  ProgressMode progress = ProgressMode::Auto;  // Quiet also silences the status lines
  std::FILE* table = stdout;                   // where the metrics table goes; nullptr: nowhere
  output::VideoCodec video_codec = output::VideoCodec::H264;  // --video-codec
  std::optional<int> crf;                                     // --crf; none: the codec's default
};

// DIR/compare.mp4, or DIR/compare.mov for prores (the one container it allows).
std::filesystem::path comparison_video(const std::filesystem::path& dir, output::VideoCodec codec);

struct ComparisonResult {
  int rendered = 0;      // method frames rendered (all methods)
  int composed = 0;      // composed frames written
  int stop_signal = 0;   // SIGINT/SIGTERM that stopped the job early, else 0
  double seconds = 0.0;  // wall time of run()
  output::MetricsReport metrics;
  std::filesystem::path video;  // comparison_video (written unless stopped)
};

// The default methods of `compare` and of the demo's comparison.
std::vector<path::OrientationMethod> default_comparison_methods();

// --methods: a comma list of two or more distinct orientation methods. Exit
// 64 naming the valid ones otherwise. Empty text: the default.
std::vector<path::OrientationMethod> parse_comparison_methods(const std::string& text);

class ComparisonJob {
 public:
  // Throws Error 64 (fewer than two methods, frames out of range, lagrange
  // on a loop) or 73 (an output directory cannot be written).
  explicit ComparisonJob(ComparisonRequest request);

  const ComparisonRequest& request() const { return request_; }
  // One render job per method, into DIR/<method>/frame_####.png.
  const std::vector<RenderRequest>& renders() const { return renders_; }
  std::filesystem::path composed_frame(int frame) const;

  // Renders, composes, encodes, plots and measures (see the top of this
  // file). A stop signal ends it between frames with stop_signal set (the
  // complete frames stay; a rerun resumes). Errors: 66 (a frame file
  // unreadable), 73 (an output not writable, ffmpeg failing).
  ComparisonResult run(const render::EmbreeScene& scene) const;

 private:
  // The stages of run(), in order. Each of the last three returns false
  // when a stop signal ended it (result.stop_signal set).
  std::vector<plot::NamedPath> write_numbers_and_plots(ComparisonResult& result) const;
  bool render_methods(const render::EmbreeScene& scene, const std::vector<plot::NamedPath>& named,
                      std::set<int>& fresh, ComparisonResult& result) const;
  bool compose_frames(const plot::ComparisonComposer& composer, const std::set<int>& fresh,
                      std::vector<std::filesystem::path>& finals, ComparisonResult& result) const;
  void write_video_and_report(const plot::ComparisonComposer& composer,
                              const std::vector<plot::NamedPath>& named,
                              const std::vector<std::filesystem::path>& finals,
                              ComparisonResult& result) const;

  ComparisonRequest request_;
  std::vector<RenderRequest> renders_;
  output::OutputPattern composed_;
};

// ComparisonJob(request).run(scene): the demo's one call.
ComparisonResult run_comparison(const render::EmbreeScene& scene, ComparisonRequest request);

}  // namespace pathcast::app
