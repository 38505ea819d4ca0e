#include "plot/plot_output.h"

#include <vector>

#include "output/atomic_file.h"
#include "plot/plot_raster.h"
#include "plot/plot_svg.h"

namespace pathcast::plot {
namespace {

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

PlotFiles write_plot(const Plot& plot, const PlotStyle& style, const std::filesystem::path& out_stem) {
  // Both encodings first: no file is touched if either cannot be produced.
  const Font font(style.font_path);
  const PlotLayout layout = layout_plot(plot, style, font);
  const std::string svg = render_plot_svg(plot, layout, style);
  Canvas canvas(style.width, style.height, kBackground);
  draw_plot(canvas, plot, layout, style, font);
  const std::vector<unsigned char> png = encode_png(canvas.to_image(image::PixelType::UInt8));

  PlotFiles files{with_suffix(out_stem, ".svg"), with_suffix(out_stem, ".png")};
  output::write_file_atomically(files.svg,
                                std::span(reinterpret_cast<const unsigned char*>(svg.data()), svg.size()));
  output::write_file_atomically(files.png, png);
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

}  // namespace pathcast::plot
