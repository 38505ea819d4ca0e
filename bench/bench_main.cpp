// pathcast_bench: pathcast against the Embree limit, in one run (see
// BENCHMARKS.md). Every figure is a median over --repeat interleaved rounds.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <sstream>
#include <string>

#include "bench_common.h"
#include "bench_options.h"
#include "render/frame_renderer.h"

namespace pathcast::bench {

bool Options::wants(const std::string& s) const {
  return std::find(sections.begin(), sections.end(), s) != sections.end();
}

namespace {

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// "10k", "2M", "300000"
std::int64_t count(const std::string& text) {
  std::size_t used = 0;
  const double v = std::stod(text, &used);
  const std::string unit = text.substr(used);
  const double scale = unit == "k" || unit == "K" ? 1e3 : unit == "m" || unit == "M" ? 1e6 : 1.0;
  if (!unit.empty() && scale == 1.0)
    throw CLI::ValidationError("size", "expected e.g. 10k, 2M or 300000: " + text);
  return static_cast<std::int64_t>(v * scale);
}

Resolution resolution(const std::string& text) {
  int w = 0, h = 0;
  if (std::sscanf(text.c_str(), "%dx%d", &w, &h) != 2 || w < 1 || h < 1)
    throw CLI::ValidationError("resolution", "expected WxH, e.g. 1280x720: " + text);
  return {w, h};
}

}  // namespace
}  // namespace pathcast::bench

int main(int argc, char** argv) {
  using namespace pathcast::bench;
  Options o;
  CLI::App cli(
      "pathcast_bench: pathcast's renderer against the raw Embree loop, output, memory, path evaluation");
  bool quick = false;
  std::string sizes, resolutions, sections;
  std::int64_t probe = 0;
  std::string ply;
  cli.add_flag("--quick", quick, "small run: 10k,100k triangles, 640x360, 3 rounds, 4 poses, 8 e2e frames");
  cli.add_option("--sizes", sizes, "atrium triangle counts, e.g. 10k,100k,1M,2M (default)");
  cli.add_option("--resolutions", resolutions, "e.g. 640x360,1280x720,1920x1080 (default)");
  cli.add_option("--repeat", o.repeat, "interleaved rounds; figures are their medians (default 5)")
      ->check(CLI::PositiveNumber);
  cli.add_option("--frames", o.frames, "flythrough poses per round in the rays/robust sections (default 8)")
      ->check(CLI::PositiveNumber);
  cli.add_option("--e2e-frames", o.e2e_frames, "frames per end-to-end run (default 24)")
      ->check(CLI::PositiveNumber);
  cli.add_option("--e2e-size", o.e2e_size,
                 "atrium triangles for e2e/codecs/fit (default 300000, scenes/atrium.yaml)");
  cli.add_option("--sections", sections,
                 "comma list of rays,robust,alloc,e2e,codecs,memory,fit,path,quality,primary (default: all)");
  cli.add_option("--out-dir", o.out_dir, "scratch directory for written frames (removed after)");
  cli.add_option("--export-ply", ply,
                 "write the scene (atrium of --e2e-size triangles + ground) as PLY and exit");
  cli.add_option("--probe-memory", probe, "internal: the memory section's child process")->group("");
  try {
    cli.parse(argc, argv);
    if (probe > 0) return memory_probe(probe);
    if (!ply.empty()) return export_ply(o.e2e_size, ply);
    if (quick) {
      o.sizes = {10'000, 100'000};
      o.resolutions = {{640, 360}};
      o.repeat = 3, o.frames = 4, o.e2e_frames = 8;
    }
    if (!sizes.empty()) {
      o.sizes.clear();
      for (const std::string& s : split(sizes)) o.sizes.push_back(count(s));
    }
    if (!resolutions.empty()) {
      o.resolutions.clear();
      for (const std::string& r : split(resolutions)) o.resolutions.push_back(resolution(r));
    }
    if (!sections.empty()) o.sections = split(sections);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e);
  } catch (const std::exception& e) {  // the probe or the PLY export failed
    std::fprintf(stderr, "pathcast_bench: %s\n", e.what());
    return 1;
  }
  char self[4096] = {0};
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  o.self = n > 0 ? std::string(self, static_cast<std::size_t>(n)) : std::string(argv[0]);

  std::printf("pathcast_bench on %s\n", machine_summary().c_str());
  std::printf("kernel %s, load average at start %s\n",
              std::string(pathcast::render::to_string(pathcast::render::best_kernel())).c_str(),
              load_average().c_str());
  try {
    if (o.wants("rays")) run_rays(o);
    if (o.wants("robust")) run_robust(o);
    if (o.wants("alloc")) run_alloc(o);
    if (o.wants("e2e")) run_e2e(o);
    if (o.wants("codecs")) run_codecs(o);
    if (o.wants("memory")) run_memory(o);
    if (o.wants("fit")) run_fit(o);
    if (o.wants("path")) run_path(o);
    if (o.wants("quality")) run_quality(o);
    if (o.wants("primary")) run_primary(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pathcast_bench: %s\n", e.what());
    return 1;
  }
  std::printf("\nload average at end %s\n", load_average().c_str());
  return 0;
}
