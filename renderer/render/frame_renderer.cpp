#include "render/frame_renderer.h"

#include <tbb/parallel_for.h>

#include <string>
#include <vector>

#include "render/denoise.h"
#include "render/kernel/tile_kernel.h"

namespace pathcast::render {

namespace {

using kernel::FrameContext;
using kernel::kStage;

// The tile kernel compiled three times: `flatten` inlines everything it calls
// into each copy, so each is vectorised for its instruction set (Embree uses
// the widest one too). They compute the same bits: only IEEE add, multiply,
// divide, sqrt, compares and conversions, no FMA (contraction is off) and no
// approximate reciprocals, so the instruction set changes speed, not output.
using PartFunction = void (*)(const FrameContext&, int, int, int, int, int, int);

__attribute__((flatten)) void part_baseline(const FrameContext& c, int x0, int y0, int x1, int y1, int tx1,
                                            int ty1) {
  kernel::render_part<kernel::StreamSse2>(c, x0, y0, x1, y1, tx1, ty1);
}
#if defined(__x86_64__) && defined(__GNUC__)
#define PATHCAST_X86_KERNELS 1
__attribute__((flatten, target("avx2"))) void part_avx2(const FrameContext& c, int x0, int y0, int x1, int y1,
                                                        int tx1, int ty1) {
  kernel::render_part<kernel::StreamAvx2>(c, x0, y0, x1, y1, tx1, ty1);
}
__attribute__((flatten, target("avx512f,avx512vl,avx512bw,avx512dq,avx2"))) void part_avx512(
    const FrameContext& c, int x0, int y0, int x1, int y1, int tx1, int ty1) {
  kernel::render_part<kernel::StreamAvx512>(c, x0, y0, x1, y1, tx1, ty1);
}
#endif

Kernel supported_kernel(Kernel wanted) {
#if defined(PATHCAST_X86_KERNELS)
  static const bool avx512 = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
           __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq");
  }();
  static const bool avx2 = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2");
  }();
  if ((wanted == Kernel::Auto || wanted == Kernel::Avx512) && avx512) return Kernel::Avx512;
  if (wanted != Kernel::Baseline && avx2) return Kernel::Avx2;
#else
  (void)wanted;
#endif
  return Kernel::Baseline;
}

PartFunction part_function(Kernel kernel) {
  switch (supported_kernel(kernel)) {
#if defined(PATHCAST_X86_KERNELS)
    case Kernel::Avx512:
      return &part_avx512;
    case Kernel::Avx2:
      return &part_avx2;
#endif
    default:
      return &part_baseline;
  }
}

// Pins the SSE/AVX rounding and denormal state while a tile renders:
// flush-to-zero and denormals-are-zero, round to nearest, whatever the
// calling thread had set. Output does not depend on the caller's FP state,
// and Embree runs at full speed (it recommends FTZ/DAZ).
class FloatState {
 public:
#if defined(__SSE2__)
  FloatState() : saved_(_mm_getcsr()) { _mm_setcsr((saved_ & ~0x6000u) | 0x8040u | 0x1f80u); }
  ~FloatState() { _mm_setcsr(saved_); }

 private:
  unsigned saved_;
#endif
};

// const char*: a std::string parameter would allocate for every check of
// every frame (measured by pathcast_bench's alloc section).
void check(bool ok, const char* message) {
  if (!ok) throw Error(ExitCode::Internal, std::string("render_frame: ") + message);
}

}  // namespace

Kernel best_kernel() { return supported_kernel(Kernel::Auto); }

std::string_view to_string(Kernel kernel) {
  switch (kernel) {
    case Kernel::Auto:
      return "auto";
    case Kernel::Baseline:
      return "baseline";
    case Kernel::Avx2:
      return "avx2";
    case Kernel::Avx512:
      return "avx512";
  }
  return "unknown";
}

void render_frame(const EmbreeScene& scene, const FrameCamera& frame, const scene::RenderSettings& settings,
                  Film& film, const FrameOptions& options) {
  check(settings.width >= 1 && settings.height >= 1, "image size must be at least 1×1");
  check(settings.spp >= 1, "spp must be at least 1");
  check(settings.ao_samples >= 0, "ao_samples must not be negative");
  check(options.tile_size >= 1, "tile size must be at least 1");
  const PinholeCamera camera(frame.pose, settings.width, settings.height);
  // The denoiser's guides are the pixel-centre depth, normal and albedo, so
  // a denoised frame holds them whether or not an output writes them.
  const scene::AovSet store = scene::denoises(settings) ? scene::AovSet::all() : options.store;
  if (!film.matches(settings.width, settings.height, store))
    film.resize(settings.width, settings.height, store);

  FrameContext c{scene.handle(),
                 scene.albedo_table(),
                 scene.lighting(),
                 camera.basis(),
                 settings.integrator,
                 settings.spp,
                 settings.ao_samples,
                 frame.frame,
                 scene::denoises(settings),
                 static_cast<float>(scene.extent()),
                 static_cast<float>(10.0 / scene.extent()),
                 &film,
                 nullptr,
                 0};
  // What the denoiser asks of the kernel (render/denoise.h): its passes = 0
  // (the bench's raw films) still keeps the terms as a filtered frame would.
  if (c.keep_terms) {
    c.edge_ao = options.denoise.edge_ao;
    c.irradiance_weight = options.denoise.irradiance && settings.integrator == scene::Integrator::Shaded;
  }
  if (c.keep_terms) {
    const std::size_t n = 3 * film.pixel_count();
    if (film.terms.sky.size() != n) film.terms.sky.assign(n, 0.0f);
    if (film.terms.sky_albedo.size() != n) film.terms.sky_albedo.assign(n, 0.0f);
  }
  std::vector<PinholeCamera::Basis> shutter_cameras;
  for (const path::Pose& p : frame.shutter)
    shutter_cameras.push_back(PinholeCamera(p, settings.width, settings.height).basis());
  if (!shutter_cameras.empty()) {
    c.shutter_cameras = shutter_cameras.data();
    c.shutter_bins = static_cast<int>(shutter_cameras.size());
  }

  const PartFunction render_part = part_function(options.kernel);
  const int tile = options.tile_size;
  const int tiles_x = (settings.width + tile - 1) / tile;
  const int tiles_y = (settings.height + tile - 1) / tile;
  tbb::parallel_for(0, tiles_x * tiles_y, [&](int t) {
    const FloatState float_state;
    const int x0 = (t % tiles_x) * tile, y0 = (t / tiles_x) * tile;
    const int x1 = std::min(x0 + tile, settings.width), y1 = std::min(y0 + tile, settings.height);
    // Large tiles are staged in parts; part edges are multiples of 4 from
    // the tile's origin, so the blocks are the same as without parts.
    for (int py = y0; py < y1; py += kStage)
      for (int px = x0; px < x1; px += kStage)
        render_part(c, px, py, std::min(px + kStage, x1), std::min(py + kStage, y1), x1, y1);
  });
  scene.check_device("rendering a frame");
  if (c.keep_terms)
    denoise_sky_term(
        film, camera.basis(), settings.integrator == scene::Integrator::Shaded, options.denoise,
        options.kernel != Kernel::Baseline && supported_kernel(Kernel::Avx2) != Kernel::Baseline);
}

}  // namespace pathcast::render
