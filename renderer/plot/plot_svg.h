// The SVG side of the plots: hand-written SVG 1.1 text from the same layout
// the PNG is drawn from. Each series is exactly one <polyline class="series">
// (grid, ticks and markers are <line>s), so a reader can pick curves out.
#pragma once

#include <string>
#include <string_view>

#include "plot/plot_layout.h"

namespace pathcast::plot {

std::string render_plot_svg(const Plot& plot, const PlotLayout& layout, const PlotStyle& style);
std::string render_plot_svg(const Plot& plot, const PlotStyle& style);

// Text made safe for XML character data and attribute values.
std::string xml_escape(std::string_view text);

}  // namespace pathcast::plot
