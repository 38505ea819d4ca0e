// End-to-end and codec sections: the frame loop of `pathcast render`
// (app::render_frames, the same code the command runs after building the
// scene) with no output, EXR, and EXR + PNG; and what each encoder costs.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/half.h>
#include <OpenImageIO/imageio.h>
#include <time.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "../tests/output/exr_oiio_reference.h"
#include "app/demo_assets.h"
#include "app/render_job.h"
#include "bench_common.h"
#include "bench_options.h"
#include "image/png_encoder.h"
#include "io/scene_loader.h"
#include "output/exr_writer.h"
#include "output/frame_writer.h"
#include "output/half_convert.h"
#include "render/embree_scene.h"
#include "render/frame_renderer.h"

namespace pathcast::bench {

namespace fs = std::filesystem;

namespace {

double cpu_seconds(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The atrium as `pathcast render scenes/atrium.yaml` renders it: the
// scene's own render settings (spp 4, ao 2, denoised), 1280x720.
scene::SceneDescription shipped_atrium(std::int64_t triangles) {
  io::Diagnostics diagnostics;
  const scene::SceneDescription shipped =
      io::parse_scene(app::demo_scene_yaml(), app::kDemoSceneName, diagnostics);
  scene::SceneDescription d = atrium_scene(triangles, 1280, 720, scene::Integrator::Shaded);
  d.render = shipped.render;
  d.render.width = 1280;
  d.render.height = 720;
  return d;
}

}  // namespace

void run_e2e(const Options& o) {
  const scene::SceneDescription d = shipped_atrium(o.e2e_size);
  std::printf(
      "\n== e2e: pathcast render frame loop, atrium %lld triangles, shaded 1280x720 spp %d ao %d denoise %s "
      "(the scene's defaults), %d frames x %d rounds ==\n",
      static_cast<long long>(o.e2e_size), d.render.spp, d.render.ao_samples, d.render.denoise ? "on" : "off",
      o.e2e_frames, o.repeat);
  const render::EmbreeScene scene(d);
  const path::CameraPath path = atrium_path();
  const fs::path dir = fs::path(o.out_dir) / "e2e";
  fs::create_directories(dir);
  struct Variant {
    const char* name;
    std::optional<output::OutputPattern> pattern;
    scene::AovSet aovs;
    std::vector<double> fps, cpu;  // frames/s, process CPU s per frame
    double bytes = 0;
  };
  const scene::AovSet all = scene::AovSet::all(), z = scene::AovSet{};
  std::vector<Variant> variants;
  variants.push_back({"render only (--no-output)", std::nullopt, z, {}, {}, 0});
  variants.push_back(
      {"EXR (default: Z)", output::OutputPattern((dir / "a_####.exr").string()), z, {}, {}, 0});
  variants.push_back(
      {"EXR + PNG (default: Z)", output::OutputPattern((dir / "b_####.exr").string(), true), z, {}, {}, 0});
  variants.push_back(
      {"EXR --aovs all", output::OutputPattern((dir / "c_####.exr").string()), all, {}, {}, 0});
  variants.push_back(
      {"EXR + PNG --aovs all", output::OutputPattern((dir / "d_####.exr").string(), true), all, {}, {}, 0});
  variants.push_back({"PNG only", output::OutputPattern((dir / "e_####.png").string()), z, {}, {}, 0});
  for (int r = 0; r <= o.repeat; ++r)  // round 0 warms up
    for (Variant& v : variants) {
      scene::RenderSettings settings = d.render;
      settings.aovs = v.aovs;
      app::RenderRequest request{path, settings,     spread_frames(path, o.e2e_frames), v.pattern,
                                 true, std::nullopt, app::ProgressMode::Quiet};
      const app::FramePlan plan = app::plan_frames(request);
      const double cpu_start = cpu_seconds(CLOCK_PROCESS_CPUTIME_ID);
      const app::JobResult result = app::render_frames(scene, request, plan);
      if (r > 0) {
        v.fps.push_back(result.rendered / result.seconds);
        v.cpu.push_back((cpu_seconds(CLOCK_PROCESS_CPUTIME_ID) - cpu_start) / result.rendered);
      }
      if (v.pattern && r == o.repeat) {
        for (int k : request.frames)
          for (const output::OutputTarget& t : v.pattern->targets(k)) v.bytes += fs::file_size(t.path);
        v.bytes /= static_cast<double>(request.frames.size());
      }
    }
  std::printf("%-28s %10s %8s %10s %12s %10s\n", "output", "frames/s", "ratio", "MB/frame", "CPU s/frame",
              "CPU bound");
  const std::vector<double>&base = variants[0].fps, &base_cpu = variants[0].cpu;
  for (const Variant& v : variants) {
    std::vector<double> ratio, bound;
    for (std::size_t i = 0; i < v.fps.size(); ++i) {
      ratio.push_back(v.fps[i] / base[i]);
      bound.push_back(base_cpu[i] / v.cpu[i]);
    }
    std::printf("%-28s %10.2f %8.3f %10.2f %12.3f %10.3f\n", v.name, median(v.fps), median(ratio),
                v.bytes / 1e6, median(v.cpu), median(bound));
  }
  std::printf(
      "(ratio = frames/s over render-only frames/s, median of per-round ratios; CPU bound = render-only CPU "
      "per frame over this row's: the ratio if every core were busy all the time)\n");
  fs::remove_all(dir);
}

namespace {

// Every channel of an in-memory EXR as stored (half or float), decoded by OIIO.
struct Decoded {
  std::vector<std::string> names;
  std::vector<unsigned char> pixels;  // native per-channel types
  bool ok = false;
};

// An EXR read from memory; `reader` holds the bytes and must outlive it.
std::unique_ptr<OIIO::ImageInput> open_exr(OIIO::Filesystem::IOMemReader& reader) {
  OIIO::ImageSpec config;
  void* proxy = &reader;
  config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
  return OIIO::ImageInput::open("bench.exr", &config);
}

Decoded decode(std::vector<unsigned char>& bytes) {
  Decoded d;
  OIIO::Filesystem::IOMemReader reader(bytes.data(), bytes.size());
  auto in = open_exr(reader);
  if (!in) return d;
  const OIIO::ImageSpec& spec = in->spec();
  d.names = spec.channelnames;
  d.pixels.resize(spec.image_bytes(true));
  d.ok = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UNKNOWN, d.pixels.data());
  return d;
}

// Whether Z reads back bit for bit and N, albedo as the nearest halves of
// the film's values (the contract of docs/aovs.md), for the channels present.
bool aovs_exact(const render::Film& film, std::vector<unsigned char>& bytes) {
  OIIO::Filesystem::IOMemReader reader(bytes.data(), bytes.size());
  auto in = open_exr(reader);
  if (!in) return false;
  const OIIO::ImageSpec spec = in->spec();
  const int nc = spec.nchannels;
  std::vector<float> back(film.pixel_count() * static_cast<std::size_t>(nc));
  if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, back.data())) return false;
  const int z = spec.channelindex("Z"), n = spec.channelindex("N.X"), a = spec.channelindex("albedo.R");
  for (std::size_t i = 0; i < film.pixel_count(); ++i) {
    const float* p = &back[i * static_cast<std::size_t>(nc)];
    if (z >= 0 && std::memcmp(&p[z], &film.depth[i], sizeof(float)) != 0) return false;
    for (int c = 0; c < 3; ++c) {
      if (n >= 0 && p[n + c] != float(half(film.normal[3 * i + c]))) return false;
      if (a >= 0 && p[a + c] != float(half(film.albedo[3 * i + c]))) return false;
    }
  }
  return true;
}

struct Timing {
  double cpu_ms, wall_ms;  // medians; CPU = the whole process (OpenEXR/OIIO threads included)
};

}  // namespace

void run_codecs(const Options& o) {
  const scene::SceneDescription d = shipped_atrium(o.e2e_size);
  std::printf("\n== codecs: one shaded 1280x720 frame (spp %d ao %d denoise %s) encoded, medians of %d ==\n",
              d.render.spp, d.render.ao_samples, d.render.denoise ? "on" : "off", o.repeat);
  const render::EmbreeScene scene(d);
  const path::CameraPath path = atrium_path();
  const int k = path.frame_count() / 2;
  const path::Pose pose = path.pose_at(path.frame_time(k));
  render::Film film;
  render::render_frame(scene, {pose, k}, d.render, film);
  auto time = [&](auto&& encode, std::vector<unsigned char>& bytes) {
    std::vector<double> cpu, wall;
    for (int r = 0; r < o.repeat; ++r) {
      const double cpu_start = cpu_seconds(CLOCK_PROCESS_CPUTIME_ID);
      const auto start = Clock::now();
      bytes = encode();
      wall.push_back(1e3 * seconds_since(start));
      cpu.push_back(1e3 * (cpu_seconds(CLOCK_PROCESS_CPUTIME_ID) - cpu_start));
    }
    return Timing{median(cpu), median(wall)};
  };
  const output::FrameMetadata meta = output::make_frame_metadata(k, pose, "squad", "bezier", "bench");

  // The reference: the OIIO writer (same channels), whose decoded pixels
  // every lossless OpenEXR row must reproduce bit for bit; the rows below
  // the two default ones write every AOV (--aovs all).
  const scene::AovSet all = scene::AovSet::all(), z = scene::AovSet{};
  std::vector<unsigned char> old_bytes, old_z_bytes;
  const Timing old_t = time([&] { return output::encode_exr_oiio(film, meta, all); }, old_bytes);
  const Timing old_z = time([&] { return output::encode_exr_oiio(film, meta, z); }, old_z_bytes);
  const Decoded reference = decode(old_bytes), reference_z = decode(old_z_bytes);
  std::printf("%-40s %8s %8s %7s %10s %12s\n", "encoder", "CPU ms", "wall ms", "MB", "AOVs", "pixels=OIIO");
  auto row = [&](const std::string& name, const Timing& t, std::vector<unsigned char>& bytes, bool exr) {
    const char* same = "-";
    if (exr) {
      const Decoded back = decode(bytes);
      const Decoded& ref = back.names == reference_z.names ? reference_z : reference;
      same = back.ok && ref.ok && back.names == ref.names && back.pixels == ref.pixels ? "identical"
                                                                                       : "DIFFERENT";
    }
    std::printf("%-40s %8.1f %8.1f %7.2f %10s %12s\n", name.c_str(), t.cpu_ms, t.wall_ms, bytes.size() / 1e6,
                exr ? (aovs_exact(film, bytes) ? "exact" : "LOSSY") : "-", same);
  };
  std::vector<unsigned char> bytes;
  using C = output::ExrCompression;
  row("OIIO writer, default Z (zip:1)", old_z, old_z_bytes, true);
  row("pathcast encode_exr, default Z", time([&] { return output::encode_exr(film, meta); }, bytes), bytes,
      true);
  for (const C c : {C::Zips, C::Piz, C::None, C::Dwaa}) {
    output::ExrEncoding e;
    e.compression = c;
    const Timing t = time([&] { return output::encode_exr_openexr(film, meta, e); }, bytes);
    row(std::string("  default Z, --exr-compression ") + std::string(output::to_string(c)), t, bytes, true);
  }
  row("OIIO writer, --aovs all (zip:1)", old_t, old_bytes, true);
  const struct {
    const char* name;
    output::ExrEncoding encoding;
  } variants[] = {{"none", {C::None, 1, 0, false, all}},
                  {"rle", {C::Rle, 1, 0, false, all}},
                  {"piz", {C::Piz, 1, 0, false, all}},
                  {"dwaa (lossy)", {C::Dwaa, 1, 0, false, all}},
                  {"zips:1 zlib", {C::Zips, 1, 0, false, all}},
                  {"zip:1 zlib", {C::Zip, 1, 0, false, all}},
                  {"zip:1 zlib, 2 OpenEXR threads", {C::Zip, 1, 2, false, all}},
                  {"zips:1 libdeflate", {C::Zips, 1, 0, true, all}},
                  {"zip:1 libdeflate (--aovs all)", {C::Zip, 1, 0, true, all}},
                  {"zip:4 libdeflate", {C::Zip, 4, 0, true, all}}};
  for (const auto& v : variants) {
    const Timing t = time([&] { return output::encode_exr_openexr(film, meta, v.encoding); }, bytes);
    row(std::string("EXR ") + v.name, t, bytes, true);
  }
  std::vector<std::uint16_t> halves(film.rgba.size());
  for (bool f16c : {false, true}) {
    if (f16c && !output::halves_use_f16c()) continue;
    const Timing t = time(
        [&] {
          (f16c ? output::floats_to_halves : output::floats_to_halves_portable)(film.rgba.data(),
                                                                                halves.data(), halves.size());
          return std::vector<unsigned char>();
        },
        bytes);
    row(std::string("  of which beauty float->half, ") + (f16c ? "F16C" : "portable"), t, bytes, false);
  }
  // PNG (BENCHMARKS.md#png-encoding): the OIIO (libpng) writer pathcast
  // used before — zlib level 1, libpng's per-row filter choice — and our
  // encoder by filter and libdeflate level, on the same 8-bit pixels; every
  // row decodes (OIIO) to exactly those pixels.
  const std::vector<std::uint8_t> rgb8 = output::to_srgb8(film.rgba.data(), film.width, film.height, 4);
  const auto png_same = [&](const std::vector<unsigned char>& png) {
    OIIO::Filesystem::IOMemReader reader(png.data(), png.size());
    OIIO::ImageSpec config;
    void* proxy = &reader;
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    auto in = OIIO::ImageInput::open("frame.png", &config);
    std::vector<std::uint8_t> back(rgb8.size());
    return in && in->spec().nchannels == 3 &&
           in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, back.data()) && back == rgb8;
  };
  const auto png_row = [&](const std::string& name, const Timing& t, const std::vector<unsigned char>& png) {
    std::printf("%-40s %8.1f %8.1f %7.2f %10s %12s\n", name.c_str(), t.cpu_ms, t.wall_ms, png.size() / 1e6,
                "-", png_same(png) ? "same pixels" : "DIFFERENT");
  };
  const Timing libpng = time(
      [&] {
        std::vector<unsigned char> png;
        OIIO::Filesystem::IOVecOutput sink(png);
        OIIO::ImageSpec spec(film.width, film.height, 3, OIIO::TypeDesc::UINT8);
        void* proxy = &sink;
        spec.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
        spec.attribute("png:compressionLevel", 1);
        auto out = OIIO::ImageOutput::create("png");
        if (!out || !out->open("frame.png", spec) || !out->write_image(OIIO::TypeDesc::UINT8, rgb8.data()) ||
            !out->close())
          png.clear();
        return png;
      },
      bytes);
  png_row("PNG, OIIO/libpng zlib 1 (before)", libpng, bytes);
  using F = image::PngFilter;
  const std::pair<F, const char*> filters[] = {
      {F::None, "none"}, {F::Sub, "sub"}, {F::Up, "up"}, {F::Paeth, "paeth"}, {F::Adaptive, "per-row"}};
  for (const auto& [filter, filter_name] : filters)
    for (int level : {1, 2, 4, 6}) {
      image::PngOptions po;
      po.level = level;
      po.filter = filter;
      const Timing t =
          time([&] { return image::encode_png(rgb8.data(), film.width, film.height, 3, po); }, bytes);
      png_row(std::string("PNG libdeflate ") + std::to_string(level) + ", " + filter_name +
                  (filter == image::kPngFilter && level == image::kPngLevel ? " (default)" : ""),
              t, bytes);
    }
  const Timing whole = time([&] { return output::encode_png(film); }, bytes);
  row("PNG frame (sRGB + dither + default encoder)", whole, bytes, false);
  const Timing srgb = time(
      [&] {
        const std::vector<std::uint8_t> rgb = output::to_srgb8(film.rgba.data(), film.width, film.height, 4);
        return std::vector<unsigned char>(rgb.begin(), rgb.begin() + 1);
      },
      bytes);
  row("  of which sRGB + dither (to_srgb8)", srgb, bytes, false);
  std::printf(
      "(all on this thread except the OIIO row, where OpenEXR may use its pool, and the 2-thread row; "
      "pixels=OIIO: every channel decoded bit for bit equal to the OIIO writer's with the same channels; "
      "AOVs "
      "exact: Z bit for bit, N and albedo the nearest halves)\n");
}

}  // namespace pathcast::bench
