#include "render_images.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <set>
#include <vector>

#include "run_pathcast.h"

namespace pathcast::testing {

namespace fs = std::filesystem;

void write_text(const fs::path& file, const std::string& text) {
  if (file.has_parent_path()) fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

std::vector<std::string> list_dir(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(scratch_dir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Image read_image(const fs::path& file) {
  Image image;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    image.error = file.string() + ": no such file";
    return image;
  }
  if (fs::file_size(file, ec) == 0) {
    image.error = file.string() + ": empty file";
    return image;
  }
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) {
    image.error = file.string() + ": " + OIIO::geterror();
    return image;
  }
  const OIIO::ImageSpec& spec = in->spec();
  image.width = spec.width;
  image.height = spec.height;
  image.channels = spec.nchannels;
  image.pixels.resize(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  if (spec.width <= 0 || spec.height <= 0 ||
      !in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data()))
    image.error = file.string() + ": cannot read pixels: " + in->geterror();
  return image;
}

std::size_t distinct_pixels(const Image& image) {
  std::set<std::vector<float>> seen;
  const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
  for (std::size_t i = 0; i < n; ++i)
    seen.emplace(image.pixels.begin() + i * image.channels, image.pixels.begin() + (i + 1) * image.channels);
  return seen.size();
}

int video_frame_count(const fs::path& video) {
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames -of csv=p=0 '" +
      video.string() + "' 2>/dev/null";
  std::FILE* p = ::popen(command.c_str(), "r");
  if (!p) return -1;
  int frames = -1;
  if (std::fscanf(p, "%d", &frames) != 1) frames = -1;
  ::pclose(p);
  return frames;
}

Comparison compare_images(const fs::path& rendered, const fs::path& reference, const CompareThresholds& t) {
  Comparison out;
  // Read both fully first: ImageBuf reads lazily and would treat an
  // unreadable file as an error only deep inside compare.
  const Image a = read_image(rendered), b = read_image(reference);
  if (!a.ok()) return {false, "rendered image: " + a.error};
  if (!b.ok()) return {false, "reference image: " + b.error};
  if (a.width != b.width || a.height != b.height || a.channels < 4 || b.channels < 4)
    return {false, "size or channels differ: rendered " + std::to_string(a.width) + "x" +
                       std::to_string(a.height) + "x" + std::to_string(a.channels) + ", reference " +
                       std::to_string(b.width) + "x" + std::to_string(b.height) + "x" +
                       std::to_string(b.channels)};
  OIIO::ImageBuf A(rendered.string()), B(reference.string());
  OIIO::ROI roi = OIIO::get_roi(A.spec());
  roi.chbegin = 0;
  roi.chend = 4;  // beauty RGBA; the AOVs are checked by the analytic tests
  const OIIO::ImageBufAlgo::CompareResults r =
      OIIO::ImageBufAlgo::compare(A, B, static_cast<float>(t.fail), static_cast<float>(t.fail), roi);
  // OIIO 2.4 also sets `error` whenever some value fails the threshold;
  // only with no failure is it a real error (both files were read above).
  if (r.error && r.nfail == 0) return {false, "OIIO compare failed: " + OIIO::geterror()};
  const double pixels = static_cast<double>(a.width) * a.height;
  const double percent = 100.0 * static_cast<double>(r.nfail) / pixels;
  char stats[256];
  std::snprintf(stats, sizeof stats,
                "%llu pixels over %.4g (%.4f %%, allowed %.4g %%), max error %.5g at (%d, %d) "
                "channel %d (hard limit %.4g), mean %.3g",
                static_cast<unsigned long long>(r.nfail), t.fail, percent, t.fail_percent, r.maxerror, r.maxx,
                r.maxy, r.maxc, t.hard_fail, r.meanerror);
  out.message = stats;
  out.passed = percent <= t.fail_percent && r.maxerror <= t.hard_fail;
  return out;
}

}  // namespace pathcast::testing
