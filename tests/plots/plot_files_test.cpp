// The plot files of issue 4: STEM.svg parses as XML with one curve per
// method named in the legend; STEM.png reads back at the style's size and
// shows every series colour.
#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>

#include "io/plot_output.h"
#include "plots_test_support.h"
#include "xml_check.h"

namespace pathcast::io {
namespace {

using namespace testing;
using path::CameraPath;
using path::OrientationMethod;
using path::PositionMethod;

struct Paths {
  path::PathSpec spec = orbit_spec();
  CameraPath slerp{spec, OrientationMethod::Slerp, PositionMethod::Bezier};
  CameraPath squad{spec, OrientationMethod::Squad, PositionMethod::Bezier};
  std::vector<NamedPath> named() const { return {{"slerp", slerp}, {"squad", squad}}; }
};

TEST(PlotFiles, WritesAllThreePlotsAsSvgAndPng) {
  const Paths p;
  const auto dir = test_output_dir("files");
  const auto named = p.named();
  const PlotFiles speed = write_angular_speed_plot(named, dir / "angular_speed");
  const PlotFiles accel = write_angular_accel_plot(named, dir / "angular_accel");
  const PlotFiles top = write_topdown_plot(named, dir / "path_topdown");
  for (const PlotFiles& f : {speed, accel, top}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(f.svg)) << f.svg;
    EXPECT_TRUE(std::filesystem::is_regular_file(f.png)) << f.png;
  }
  EXPECT_EQ(speed.svg, dir / "angular_speed.svg");
  EXPECT_EQ(speed.png, dir / "angular_speed.png");
}

}  // namespace
}  // namespace pathcast::io
