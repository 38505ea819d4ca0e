// End-to-end and codec sections: the frame loop of `pathcast render`
// (app::render_frames, the same code the command runs after building the
// scene) with no output, EXR, and EXR + PNG; and what each encoder costs.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstring>
#include <filesystem>

#include "app/render_job.h"
#include "bench_common.h"
#include "bench_options.h"
#include "output/frame_writer.h"
#include "render/embree_scene.h"
#include "render/frame_renderer.h"

namespace pathcast::bench {

namespace fs = std::filesystem;

void run_e2e(const Options& o) {
  const scene::SceneDescription d = atrium_scene(o.e2e_size, 1280, 720, scene::Integrator::Shaded);
  std::printf("\n== e2e: pathcast render frame loop, atrium %lld triangles, shaded 1280x720 spp 1 ao %d, %d frames x "
              "%d rounds ==\n",
              static_cast<long long>(o.e2e_size), d.render.ao_samples, o.e2e_frames, o.repeat);
  const render::EmbreeScene scene(d);
  const path::CameraPath path = atrium_path();
  const fs::path dir = fs::path(o.out_dir) / "e2e";
  fs::create_directories(dir);
  struct Variant {
    const char* name;
    std::optional<output::OutputPattern> pattern;
    std::vector<double> fps;
    double bytes = 0;
  };
  std::vector<Variant> variants;
  variants.push_back({"render only (--no-output)", std::nullopt, {}, 0});
  variants.push_back({"EXR", output::OutputPattern((dir / "a_####.exr").string()), {}, 0});
  variants.push_back({"EXR + PNG", output::OutputPattern((dir / "b_####.exr").string(), true), {}, 0});
  for (int r = 0; r <= o.repeat; ++r)  // round 0 warms up
    for (Variant& v : variants) {
      app::RenderRequest request{path, d.render, spread_frames(path, o.e2e_frames), v.pattern, true, std::nullopt,
                                 app::ProgressMode::Quiet};
      const app::FramePlan plan = app::plan_frames(request);
      const app::JobResult result = app::render_frames(scene, request, plan);
      if (r > 0) v.fps.push_back(result.rendered / result.seconds);
      if (v.pattern && r == o.repeat) {
        for (int k : request.frames)
          for (const output::OutputTarget& t : v.pattern->targets(k)) v.bytes += fs::file_size(t.path);
        v.bytes /= static_cast<double>(request.frames.size());
      }
    }
  std::printf("%-28s %10s %8s %10s\n", "output", "frames/s", "ratio", "MB/frame");
  std::vector<double> base = variants[0].fps;
  for (const Variant& v : variants) {
    std::vector<double> ratio;
    for (std::size_t i = 0; i < v.fps.size(); ++i) ratio.push_back(v.fps[i] / base[i]);
    std::printf("%-28s %10.2f %8.3f %10.2f\n", v.name, median(v.fps), median(ratio), v.bytes / 1e6);
  }
  std::printf("(ratio = frames/s over render-only frames/s, median of per-round ratios)\n");
  fs::remove_all(dir);
}

namespace {

// An EXR with pathcast's channel layout at a given compression, in memory.
std::vector<unsigned char> exr_with(const render::Film& film, const std::string& compression) {
  OIIO::ImageSpec spec(film.width, film.height, 11, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"R", "G", "B", "A", "Z", "N.X", "N.Y", "N.Z", "albedo.R", "albedo.G", "albedo.B"};
  spec.channelformats.assign(11, OIIO::TypeDesc::FLOAT);
  for (int c = 0; c < 4; ++c) spec.channelformats[c] = OIIO::TypeDesc::HALF;
  spec.attribute("compression", compression);
  std::vector<float> pixels(film.pixel_count() * 11);
  for (std::size_t i = 0; i < film.pixel_count(); ++i) {
    float* p = &pixels[11 * i];
    for (int c = 0; c < 4; ++c) p[c] = film.rgba[4 * i + c];
    p[4] = film.depth[i];
    for (int c = 0; c < 3; ++c) p[5 + c] = film.normal[3 * i + c], p[8 + c] = film.albedo[3 * i + c];
  }
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput sink(bytes);
  void* proxy = &sink;
  spec.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
  auto out = OIIO::ImageOutput::create("exr");
  if (!out->open("bench.exr", spec) || !out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) || !out->close())
    std::fprintf(stderr, "exr %s: %s\n", compression.c_str(), out->geterror().c_str());
  return bytes;
}

// Whether the float channels (Z, N, albedo) read back bit for bit.
bool floats_lossless(const render::Film& film, std::vector<unsigned char>& bytes) {
  OIIO::Filesystem::IOMemReader reader(bytes.data(), bytes.size());
  OIIO::ImageSpec config;
  void* proxy = &reader;
  config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
  auto in = OIIO::ImageInput::open("bench.exr", &config);
  if (!in) return false;
  std::vector<float> back(film.pixel_count() * 7);
  if (!in->read_image(0, 0, 4, 11, OIIO::TypeDesc::FLOAT, back.data())) return false;
  for (std::size_t i = 0; i < film.pixel_count(); ++i) {
    const float want[7] = {film.depth[i],      film.normal[3 * i],     film.normal[3 * i + 1], film.normal[3 * i + 2],
                           film.albedo[3 * i], film.albedo[3 * i + 1], film.albedo[3 * i + 2]};
    if (std::memcmp(want, &back[7 * i], sizeof want) != 0) return false;
  }
  return true;
}

}  // namespace

void run_codecs(const Options& o) {
  std::printf("\n== codecs: one shaded 1280x720 frame encoded on one thread, medians of %d ==\n", o.repeat);
  const scene::SceneDescription d = atrium_scene(o.e2e_size, 1280, 720, scene::Integrator::Shaded);
  const render::EmbreeScene scene(d);
  const path::CameraPath path = atrium_path();
  const int k = path.frame_count() / 2;
  const path::Pose pose = path.pose_at(path.frame_time(k));
  render::Film film;
  render::render_frame(scene, pose, d.render, k, film);
  std::printf("%-26s %9s %9s %10s\n", "encoder", "ms", "MB", "float data");
  auto time = [&](auto&& encode, std::vector<unsigned char>& bytes) {
    std::vector<double> ms;
    for (int r = 0; r < o.repeat; ++r) {
      const auto start = Clock::now();
      bytes = encode();
      ms.push_back(1e3 * seconds_since(start));
    }
    return median(ms);
  };
  const output::FrameMetadata meta = output::make_frame_metadata(k, pose, "squad", "bezier", "bench");
  std::vector<unsigned char> bytes;
  double ms = time([&] { return output::encode_exr(film, meta); }, bytes);
  std::printf("%-26s %9.1f %9.2f %10s\n", "pathcast encode_exr", ms, bytes.size() / 1e6,
              floats_lossless(film, bytes) ? "lossless" : "LOSSY");
  for (const char* c : {"none", "rle", "zips", "zip:1", "zip:4", "zip:6", "piz", "pxr24", "dwaa"}) {
    ms = time([&] { return exr_with(film, c); }, bytes);
    std::printf("EXR %-22s %9.1f %9.2f %10s\n", c, ms, bytes.size() / 1e6,
                floats_lossless(film, bytes) ? "lossless" : "LOSSY");
  }
  for (int level : {0, 1, 3, 6}) {
    ms = time([&] { return output::encode_png(film, level); }, bytes);
    std::printf("PNG zlib level %-11d %9.1f %9.2f %10s\n", level, ms, bytes.size() / 1e6, "-");
  }
  std::printf("(EXR rows other than pathcast's: same channels through OIIO at that compression; OpenEXR may use "
              "its own threads)\n");
}

}  // namespace pathcast::bench
