#include "io/plot_output.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include <fmt/format.h>

#include "base/error.h"
#include "io/plot_raster.h"
#include "io/plot_svg.h"

namespace pathcast::io {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what, int err) {
  throw Error(ExitCode::CantCreate, SourceMark{file.string(), 0, 0},
              fmt::format("cannot write plot: {}: {}", what, std::strerror(err)));
}

std::filesystem::path with_suffix(const std::filesystem::path& stem, const char* ext) {
  std::filesystem::path p = stem;
  p += ext;  // appended, not replaced: a stem may itself contain dots
  return p;
}

}  // namespace

PlotStyle time_plot_style() {
  PlotStyle s;
  s.width = 1000;
  s.height = 560;
  return s;
}

PlotStyle topdown_plot_style() {
  PlotStyle s;
  s.width = 820;
  s.height = 820;
  return s;
}

void write_file_checked(const std::filesystem::path& file, std::span<const unsigned char> bytes) {
  std::error_code ec;
  if (file.has_parent_path()) {
    std::filesystem::create_directories(file.parent_path(), ec);
    if (ec) fail(file, "cannot create directory " + file.parent_path().string(), ec.value());
  }
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (!f) fail(file, "cannot open", errno);
  const std::size_t written = std::fwrite(bytes.data(), 1, bytes.size(), f);
  const int write_err = errno;
  // fclose flushes: its failure (e.g. a full disk) is as fatal as fwrite's.
  const bool flushed = std::fflush(f) == 0;
  const int flush_err = errno;
  const bool closed = std::fclose(f) == 0;
  const int close_err = errno;
  if (written != bytes.size() || !flushed || !closed) {
    // Only a regular file is ours to remove (never a device such as /dev/full).
    if (std::filesystem::is_regular_file(file, ec)) std::filesystem::remove(file, ec);
    fail(file, "write failed", written != bytes.size() ? write_err : !flushed ? flush_err : close_err);
  }
}

PlotFiles write_plot(const Plot& plot, const PlotStyle& style, const std::filesystem::path& out_stem) {
  // Both encodings first: no file is touched if either cannot be produced.
  const Font font(style.font_path);
  const PlotLayout layout = layout_plot(plot, style, font);
  const std::string svg = render_plot_svg(plot, layout, style);
  Canvas canvas(style.width, style.height, kBackground);
  draw_plot(canvas, plot, layout, style, font);
  const std::vector<unsigned char> png = encode_png(canvas.to_image(OIIO::TypeDesc::UINT8));

  PlotFiles files{with_suffix(out_stem, ".svg"), with_suffix(out_stem, ".png")};
  write_file_checked(files.svg, std::span(reinterpret_cast<const unsigned char*>(svg.data()), svg.size()));
  write_file_checked(files.png, png);
  return files;
}

PlotFiles write_angular_speed_plot(std::span<const NamedPath> paths, const std::filesystem::path& out_stem,
                                   const PlotStyle& style) {
  return write_plot(motion_plot(paths, MotionQuantity::AngularSpeed), style, out_stem);
}

PlotFiles write_angular_accel_plot(std::span<const NamedPath> paths, const std::filesystem::path& out_stem,
                                   const PlotStyle& style) {
  return write_plot(motion_plot(paths, MotionQuantity::AngularAcceleration), style, out_stem);
}

PlotFiles write_topdown_plot(std::span<const NamedPath> paths, const std::filesystem::path& out_stem,
                             const PlotStyle& style) {
  return write_plot(topdown_plot(paths), style, out_stem);
}

}  // namespace pathcast::io
