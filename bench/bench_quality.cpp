// Quality section (docs/quality.md#measured): how far frames of the atrium
// flythrough are from a converged rendering of the same frames, what they
// cost, and how much a held camera flickers, for the settings of the
// quality/time curve — all in one run, in the same build.
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bench_common.h"
#include "bench_options.h"
#include "output/frame_writer.h"
#include "render/camera.h"
#include "render/denoise.h"
#include "render/embree_scene.h"
#include "render/frame_renderer.h"

namespace pathcast::bench {

namespace {

struct Setting {
  const char* label;
  int spp, ao_samples;
  bool denoise;
  int edge_ao = render::DenoiseParams{}.edge_ao;         // extra sky rays of edge samples
  bool irradiance = render::DenoiseParams{}.irradiance;  // demodulation by the sky irradiance
};

// sRGB values (0–1, transfer function, no quantisation or dither) of a
// film's RGB: what a viewer of the PNG sees, without the PNG's dither noise.
std::vector<float> srgb(const render::Film& film) {
  std::vector<float> out(3 * film.pixel_count());
  for (std::size_t i = 0; i < film.pixel_count(); ++i)
    for (int k = 0; k < 3; ++k)
      out[3 * i + k] = static_cast<float>(output::linear_to_srgb(film.rgba[4 * i + k]));
  return out;
}

double rms_difference(const std::vector<float>& a, const std::vector<float>& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = static_cast<double>(a[i]) - static_cast<double>(b[i]);
    sum += d * d;
  }
  return std::sqrt(sum / static_cast<double>(a.size()));
}

// CPU seconds of this process (all its threads): on a shared machine the
// wall time of a frame is mostly the share of the cores other processes left.
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double psnr(double rmse) { return rmse > 0.0 ? 20.0 * std::log10(1.0 / rmse) : INFINITY; }

}  // namespace

void run_quality(const Options& o) {
  constexpr int kWidth = 640, kHeight = 360, kReferenceSpp = 512, kReferenceAo = 2;
  constexpr std::size_t kDefault = 5;  // the row of the new defaults in `settings`
  const scene::SceneDescription d = atrium_scene(o.e2e_size, kWidth, kHeight, scene::Integrator::Shaded);
  const path::CameraPath path = atrium_path();
  // Moving-camera frames: the nave, the turn to the colonnade, the gallery.
  const std::vector<int> frames = {30, 70, 110};
  const int held = 70;  // the held camera: this frame's pose, rendered as frames 70 and 71
  std::printf(
      "\n== quality: atrium %lld triangles, shaded %dx%d, frames 30,70,110 vs converged (spp %d, ao %d, no "
      "denoiser); %d rounds ==\n",
      static_cast<long long>(o.e2e_size), kWidth, kHeight, kReferenceSpp, kReferenceAo, o.repeat);
  const render::EmbreeScene scene(d);

  auto settings_for = [&](int spp, int ao, bool denoise) {
    scene::RenderSettings s = d.render;
    s.spp = spp, s.ao_samples = ao, s.denoise = denoise;
    return s;
  };
  auto pose_of = [&](int k) { return path.pose_at(path.frame_time(k)); };

  std::vector<std::vector<float>> reference;
  const auto reference_start = Clock::now();
  for (int k : frames) {
    render::Film film;
    render::render_frame(scene, {pose_of(k), k}, settings_for(kReferenceSpp, kReferenceAo, false), film);
    reference.push_back(srgb(film));
  }
  std::printf("converged reference: %.1f s for %zu frames\n", seconds_since(reference_start), frames.size());

  // "edge 0, irr off": the first filter's demodulation, no edge rays (its
  // normal weight was max(0, n·n')^32, now ^4: docs/quality.md#denoiser).
  const std::vector<Setting> settings = {
      {"old default", 1, 8, false},
      {"", 1, 8, true},
      {"", 2, 4, false},
      {"", 2, 4, true},
      {"", 4, 2, false},
      {"new default", 4, 2, true},  // kDefault
      {"", 4, 2, true, 0, false},
      {"", 4, 2, true, 0},
      {"", 4, 2, true, 4},
      {"", 4, 3, true},
      {"", 6, 2, true},
      {"", 7, 1, true, 0},
      {"", 8, 1, true, 0},
      {"", 8, 1, true, 2},
      {"", 8, 1, true},
      {"", 16, 2, true},
  };
  auto options_for = [&](const Setting& st) {
    render::FrameOptions fo;
    fo.denoise.edge_ao = st.edge_ao;
    fo.denoise.irradiance = st.irradiance;
    return fo;
  };
  std::printf("%-12s %4s %3s %7s %4s %3s | %9s %8s %9s | %8s %8s %8s | %8s\n", "setting", "spp", "ao",
              "denoise", "edge", "irr", "ms/frame", "x old", "x old CPU", "RMSE", "PSNR dB", "worst",
              "flicker");
  render::Film film;
  // Timing rounds interleave the settings, so a change of load on a shared
  // machine affects them all alike.
  std::vector<std::vector<double>> times(settings.size()), cpu(settings.size());
  for (int r = 0; r < o.repeat; ++r)
    for (std::size_t i = 0; i < settings.size(); ++i) {
      const Setting& st = settings[i];
      const scene::RenderSettings s = settings_for(st.spp, st.ao_samples, st.denoise);
      const render::FrameOptions fo = options_for(st);
      const auto start = Clock::now();
      const double cpu_start = cpu_seconds();
      for (int k : frames) render::render_frame(scene, {pose_of(k), k}, s, film, fo);
      times[i].push_back(seconds_since(start) / static_cast<double>(frames.size()));
      cpu[i].push_back((cpu_seconds() - cpu_start) / static_cast<double>(frames.size()));
    }
  const double old_ms = 1e3 * median(times[0]), old_cpu = median(cpu[0]);
  for (std::size_t i = 0; i < settings.size(); ++i) {
    const Setting& st = settings[i];
    const scene::RenderSettings s = settings_for(st.spp, st.ao_samples, st.denoise);
    const render::FrameOptions fo = options_for(st);
    double sum2 = 0.0, worst = 0.0;
    for (std::size_t f = 0; f < frames.size(); ++f) {
      render::render_frame(scene, {pose_of(frames[f]), frames[f]}, s, film, fo);
      const double e = rms_difference(srgb(film), reference[f]);
      sum2 += e * e;
      worst = std::max(worst, e);
    }
    const double ms = 1e3 * median(times[i]);
    const double rmse = std::sqrt(sum2 / static_cast<double>(frames.size()));
    // Held camera: two consecutive frame numbers, one pose.
    render::render_frame(scene, {pose_of(held), held}, s, film, fo);
    const std::vector<float> first = srgb(film);
    render::render_frame(scene, {pose_of(held), held + 1}, s, film, fo);
    const double flicker = rms_difference(first, srgb(film));
    std::printf("%-12s %4d %3d %7s %4d %3s | %9.1f %8.2f %9.2f | %8.4f %8.2f %8.4f | %8.4f\n", st.label,
                st.spp, st.ao_samples, st.denoise ? "on" : "off", st.denoise ? st.edge_ao : 0,
                st.denoise && st.irradiance ? "on" : "off", ms, ms / old_ms, median(cpu[i]) / old_cpu, rmse,
                psnr(rmse), worst, flicker);
    std::fflush(stdout);
  }

  // The filter's own settings, at the new default's samples: the raw films
  // once (passes = 0 keeps the sky term but does not filter), then each
  // variant of the filter on copies of them.
  const Setting& chosen = settings[kDefault];
  std::vector<render::Film> raw(frames.size());
  render::FrameOptions keep;
  keep.denoise.passes = 0;
  for (std::size_t f = 0; f < frames.size(); ++f)
    render::render_frame(scene, {pose_of(frames[f]), frames[f]},
                         settings_for(chosen.spp, chosen.ao_samples, true), raw[f], keep);
  struct Variant {
    const char* label;
    render::DenoiseParams params;
  };
  const render::DenoiseParams base;
  auto with = [&](auto change) {
    render::DenoiseParams p = base;
    change(p);
    return p;
  };
  const std::vector<Variant> variants = {
      {"default", base},
      {"3x3, 3 passes", with([](auto& p) { p.passes = 3; })},
      {"3x3, 5 passes", with([](auto& p) { p.passes = 5; })},
      {"5x5, 2 passes", with([](auto& p) { p.kernel_radius = 2, p.passes = 2; })},
      {"5x5, 3 passes", with([](auto& p) { p.kernel_radius = 2, p.passes = 3; })},
      {"5x5, 5 passes", with([](auto& p) { p.kernel_radius = 2, p.passes = 5; })},
      {"plane 0.5", with([](auto& p) { p.plane_tolerance = 0.5f; })},
      {"plane 2", with([](auto& p) { p.plane_tolerance = 2.0f; })},
      {"albedo 0.05", with([](auto& p) { p.albedo_tolerance = 0.05f; })},
      {"albedo 0.3", with([](auto& p) { p.albedo_tolerance = 0.3f; })},
      {"no plane test", with([](auto& p) { p.plane_tolerance = 1e9f; })},
  };
  std::printf("\ndenoiser variants at spp %d, ao %d:\n%-14s | %9s | %8s %8s\n", chosen.spp, chosen.ao_samples,
              "variant", "filter ms", "RMSE", "PSNR dB");
  for (const Variant& v : variants) {
    double sum2 = 0.0, seconds = 0.0;
    for (std::size_t f = 0; f < frames.size(); ++f) {
      film = raw[f];
      const render::PinholeCamera camera(pose_of(frames[f]), kWidth, kHeight);
      const auto start = Clock::now();
      render::denoise_sky_term(film, camera.basis(), true, v.params,
                               render::best_kernel() != render::Kernel::Baseline);
      seconds += seconds_since(start);
      const double e = rms_difference(srgb(film), reference[f]);
      sum2 += e * e;
    }
    const double rmse = std::sqrt(sum2 / static_cast<double>(frames.size()));
    std::printf("%-14s | %9.1f | %8.4f %8.2f\n", v.label, 1e3 * seconds / static_cast<double>(frames.size()),
                rmse, psnr(rmse));
  }
  std::printf(
      "(RMSE: sRGB 0-1 over all pixels and channels, root mean square over the frames; worst: the worst "
      "frame's; PSNR from RMSE; flicker: RMS sRGB difference between frames %d and %d of a held camera; x "
      "old: "
      "frame time / the old default's, wall and CPU time of the process)\n",
      held, held + 1);
}

}  // namespace pathcast::bench
