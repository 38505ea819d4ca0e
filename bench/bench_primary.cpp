// Primary section: the cheapest integrator end to end. `depth` casts one
// camera ray a pixel and shades nothing, so what is left of the frame time
// is the film and the output. On the same scene and poses, interleaved
// round by round: the raw Embree loop (nothing stored), pathcast's frame
// loop with no output, and the same loop writing the default EXR.
#include <cstdio>
#include <filesystem>

#include "app/render_job.h"
#include "bench_common.h"
#include "bench_options.h"
#include "raw_loop.h"
#include "render/embree_scene.h"

namespace pathcast::bench {

namespace fs = std::filesystem;

void run_primary(const Options& o) {
  const std::int64_t size = 1'000'000;
  const Resolution res{1280, 720};
  const scene::SceneDescription d = atrium_scene(size, res.width, res.height, scene::Integrator::Depth);
  const render::EmbreeScene scene(d);
  const path::CameraPath path = atrium_path();
  const std::vector<int> frames = spread_frames(path, o.e2e_frames);
  std::printf(
      "\n== primary: depth integrator end to end, atrium %zu triangles, %dx%d, %zu frames x %d rounds, "
      "medians ==\n",
      scene.stats().triangles, res.width, res.height, frames.size(), o.repeat);
  const fs::path dir = fs::path(o.out_dir) / "primary";
  fs::create_directories(dir);

  std::vector<path::Pose> poses;
  for (int k : frames) poses.push_back(path.pose_at(path.frame_time(k)));
  auto raw = [&] {
    const auto start = Clock::now();
    for (const path::Pose& p : poses)
      raw_frame(scene.handle(), render::PinholeCamera(p, res.width, res.height), RawShading{});
    return seconds_since(start);
  };
  auto pathcast = [&](std::optional<output::OutputPattern> pattern) {
    app::RenderRequest request{
        path, d.render, frames, std::move(pattern), true, std::nullopt, app::ProgressMode::Quiet};
    const app::FramePlan plan = app::plan_frames(request);
    const auto start = Clock::now();
    app::render_frames(scene, request, plan);
    return seconds_since(start);
  };
  const output::OutputPattern exr((dir / "p_####.exr").string());
  std::vector<double> raw_s, none_s, exr_s;
  for (int r = 0; r <= o.repeat; ++r) {  // round 0 warms up
    const double a = raw(), b = pathcast(std::nullopt), c = pathcast(exr);
    if (r == 0) continue;
    raw_s.push_back(a), none_s.push_back(b), exr_s.push_back(c);
  }
  double bytes = 0;
  for (int k : frames)
    for (const output::OutputTarget& t : exr.targets(k)) bytes += static_cast<double>(fs::file_size(t.path));
  bytes /= static_cast<double>(frames.size());

  auto ratio = [&](const std::vector<double>& s) {
    std::vector<double> v;
    for (std::size_t i = 0; i < s.size(); ++i) v.push_back(raw_s[i] / s[i]);
    return median(v);
  };
  const double n = static_cast<double>(frames.size());
  std::printf("%-34s %10s %10s %10s\n", "variant", "ms/frame", "/ raw", "MB/frame");
  std::printf("%-34s %10.1f %10.3f %10s\n", "raw Embree loop (nothing stored)", 1e3 * median(raw_s) / n, 1.0,
              "-");
  std::printf("%-34s %10.1f %10.3f %10s\n", "pathcast --no-output", 1e3 * median(none_s) / n, ratio(none_s),
              "-");
  std::printf("%-34s %10.1f %10.3f %10.2f\n", "pathcast EXR (default aovs: Z)", 1e3 * median(exr_s) / n,
              ratio(exr_s), bytes / 1e6);
  std::printf(
      "(/ raw = raw loop time over this row's for the same frames, median of per-round ratios; the pathcast "
      "rows run app::render_frames, the loop of `pathcast render` after the scene is built)\n");
  fs::remove_all(dir);
}

}  // namespace pathcast::bench
