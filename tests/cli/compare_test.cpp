// `pathcast compare` end to end (docs/cli.md#compare, docs/outputs.md#compare): the composed
// video (frames, duration, size by ffprobe), composed panels equal to the
// method frames bit for bit outside the label boxes, metrics.json showing
// the jumps the maths predicts, valid plots, resume and exit codes. Tiny
// panels (64×36) and few frames; the checks are grouped into few processes
// (every process linking OIIO pays ~0.6 s to start).
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../plots/xml_check.h"
#include "io/diagnostics.h"
#include "io/path_loader.h"
#include "path/camera_path.h"
#include "plot/compose_frame.h"
#include "run_pathcast.h"
#include "scratch_test.h"

namespace fs = std::filesystem;
using namespace pathcast::testing;

namespace {

// Four keys, unevenly spaced (0.5 s, 1 s, 0.5 s), turning all the way:
// Slerp and uniform Squad change angular velocity at the inner keys, Squad
// with its time-aware tangents does not (docs/motion.md#squad).
const char* kUnevenPath = R"(camera-path: 1
fps: 6
interpolation: {orientation: squad, position: bezier}
keys:
  - {t: 0.0, position: [0, 1.5, 7], look_at: [0, 1, 0]}
  - {t: 0.5, position: [4, 2, 5], look_at: [-1, 1, 0]}
  - {t: 1.5, position: [6, 1.5, -1], look_at: [1, 0.5, 0]}
  - {t: 2.0, position: [2, 3, -5], look_at: [0, 1, 1]}
)";

constexpr int kW = 64, kH = 36;

fs::path scene_file() { return fs::path(PATHCAST_SOURCE_DIR) / "scenes" / "primitives.yaml"; }

struct Rgb8 {
  int width = 0, height = 0;
  std::vector<unsigned char> pixels;  // RGB
  std::string error;
};

Rgb8 read_rgb8(const fs::path& file) {
  Rgb8 image;
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) {
    image.error = "cannot open " + file.string() + ": " + OIIO::geterror();
    return image;
  }
  image.width = in->spec().width;
  image.height = in->spec().height;
  image.pixels.resize(static_cast<std::size_t>(image.width) * image.height * 3);
  if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, image.pixels.data())) image.error = in->geterror();
  return image;
}

// ffprobe's view of the first video stream, decoding every frame.
nlohmann::json probe(const fs::path& video) {
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=width,height,nb_read_frames,codec_name,pix_fmt:format=duration "
      "-of json '" +
      video.string() + "' 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  if (!pipe) return {};
  std::string text;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe.get())) text.append(buffer, n);
  return nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class CompareCli : public ScratchTest {
 protected:
  void SetUp() override {
    make_dir("compare");
    path_file_ = write("uneven.yaml", kUnevenPath);
  }
  fs::path path_file_;
};

TEST_F(CompareCli, VideoPanelsMetricsPlotsAndResume) {
  const fs::path out = dir_ / "out";
  const std::vector<std::string> args = {"compare",
                                         scene_file().string(),
                                         path_file_.string(),
                                         "-o",
                                         out.string(),
                                         "--methods",
                                         "slerp,squad,squad-uniform",
                                         "--width",
                                         std::to_string(kW),
                                         "--height",
                                         std::to_string(kH),
                                         "--spp",
                                         "1",
                                         "--threads",
                                         "2"};
  const RunResult run = run_pathcast(args);
  ASSERT_EQ(run.status, 0) << run.err;

  pathcast::io::Diagnostics diagnostics;
  const pathcast::path::PathSpec spec = pathcast::io::load_camera_path(path_file_.string(), diagnostics);
  const std::vector<std::string> names = {"slerp", "squad", "squad-uniform"};
  const std::vector<pathcast::path::OrientationMethod> methods = {
      pathcast::path::OrientationMethod::Slerp, pathcast::path::OrientationMethod::Squad,
      pathcast::path::OrientationMethod::SquadUniform};
  std::vector<pathcast::path::CameraPath> cameras;
  for (auto m : methods) cameras.emplace_back(spec, m, pathcast::path::PositionMethod::Bezier);
  const int frames = cameras.front().frame_count();
  ASSERT_EQ(frames, 13);  // t = 0, 1/6, ..., 2 s

  // The composer the command used: its geometry tells where the panels are.
  std::vector<pathcast::plot::NamedPath> named;
  for (std::size_t i = 0; i < names.size(); ++i) named.push_back({names[i], cameras[i]});
  const pathcast::plot::ComparisonComposer composer(named, kW, kH);
  EXPECT_EQ(composer.width(), 3 * kW);
  EXPECT_EQ(composer.height() % 2, 0);

  // 1. The video: every frame, the path's duration, N·W × (H+G).
  const nlohmann::json info = probe(out / "compare.mp4");
  ASSERT_TRUE(info.contains("streams") && info["streams"].size() == 1) << info.dump();
  const nlohmann::json& stream = info["streams"][0];
  EXPECT_EQ(stream["codec_name"], "h264");
  EXPECT_EQ(stream["pix_fmt"], "yuv420p");
  EXPECT_EQ(stream["width"].get<int>(), composer.width());
  EXPECT_EQ(stream["height"].get<int>(), composer.height());
  EXPECT_EQ(std::stoi(stream["nb_read_frames"].get<std::string>()), frames);
  EXPECT_NEAR(std::stod(info["format"]["duration"].get<std::string>()), frames / 6.0, 0.5 / 6.0);

  // 2. Every composed frame: panels bit-identical to the method frames
  //    outside the label boxes; the labels and the strip really drawn.
  for (int k : {0, 5, frames - 1}) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", k);
    const Rgb8 composed = read_rgb8(out / "compare" / name);
    ASSERT_TRUE(composed.error.empty()) << composed.error;
    ASSERT_EQ(composed.width, composer.width());
    ASSERT_EQ(composed.height, composer.height());
    for (int i = 0; i < 3; ++i) {
      const Rgb8 panel = read_rgb8(out / names[i] / name);
      ASSERT_TRUE(panel.error.empty()) << panel.error;
      ASSERT_EQ(panel.width, kW);
      ASSERT_EQ(panel.height, kH);
      const auto rect = composer.panel_rect(i), label = composer.label_box(i);
      ASSERT_EQ(rect.x1 - rect.x0, kW);
      int differing = 0, in_label_changed = 0;
      for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
          const int fx = rect.x0 + x, fy = rect.y0 + y;
          const bool in_label = fx >= label.x0 && fx < label.x1 && fy >= label.y0 && fy < label.y1;
          for (int c = 0; c < 3; ++c) {
            const unsigned char a = panel.pixels[(static_cast<std::size_t>(y) * kW + x) * 3 + c];
            const unsigned char b =
                composed.pixels[(static_cast<std::size_t>(fy) * composed.width + fx) * 3 + c];
            if (in_label)
              in_label_changed += a != b;
            else
              differing += a != b;
          }
        }
      EXPECT_EQ(differing, 0) << names[i] << " panel of frame " << k;
      EXPECT_GT(in_label_changed, 0) << names[i] << " label of frame " << k;
    }
  }
  {  // The cursor moves with the frame: the strips of two frames differ.
    const Rgb8 a = read_rgb8(out / "compare" / "frame_0000.png");
    const Rgb8 b = read_rgb8(out / "compare" / "frame_0006.png");
    ASSERT_TRUE(a.error.empty() && b.error.empty());
    const std::size_t strip_start = static_cast<std::size_t>(composer.strip_rect().y0) * a.width * 3;
    EXPECT_NE(std::vector<unsigned char>(a.pixels.begin() + strip_start, a.pixels.end()),
              std::vector<unsigned char>(b.pixels.begin() + strip_start, b.pixels.end()));
  }

  // 3. metrics.json: the shape of docs/outputs.md#metricsjson, one entry per method, and the jumps at
  //    the inner keys (t = 0.5, 1.5) where the maths puts them.
  const nlohmann::json metrics = nlohmann::json::parse(read_bytes(out / "metrics.json"), nullptr, false);
  ASSERT_FALSE(metrics.is_discarded());
  EXPECT_EQ(metrics["keys"], 4);
  EXPECT_DOUBLE_EQ(metrics["duration"].get<double>(), 2.0);
  EXPECT_EQ(metrics["key_times"], nlohmann::json({0.5, 1.5}));
  ASSERT_EQ(metrics["orientation"].size(), 3u);
  ASSERT_EQ(metrics["position"].size(), 1u);
  EXPECT_TRUE(metrics["position"].contains("bezier"));
  for (const std::string& m : names) {
    const nlohmann::json& o = metrics["orientation"][m];
    for (const char* key :
         {"max_omega_jump", "max_alpha_jump", "rms_angular_accel", "rms_angular_jerk", "ldlj_angular",
          "sparc_angular", "total_rotation_deg", "peak_angular_speed", "omega_jumps"})
      EXPECT_TRUE(o.contains(key)) << m << " " << key;
    ASSERT_EQ(o["omega_jumps"].size(), 2u) << m;
    const double peak = o["peak_angular_speed"].get<double>();
    ASSERT_GT(peak, 0.1) << m;
    for (const auto& jump : o["omega_jumps"]) {
      if (m == "squad")
        EXPECT_LE(jump.get<double>(), 1e-6 * peak) << m;
      else
        EXPECT_GT(jump.get<double>(), 1e-2 * peak) << m;
    }
  }
  // The table on stdout: one column per method, the per-key rows.
  for (const std::string& m : names) EXPECT_NE(run.out.find(m), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("omega jump, key 1 (t=0.5 s)"), std::string::npos) << run.out;

  // 4. The plots: SVG well-formed with one curve per method, PNG readable.
  for (const char* stem : {"angular_speed", "angular_accel", "path_topdown"}) {
    const std::string svg = read_bytes(out / (std::string(stem) + ".svg"));
    const auto doc = pathcast::plot::testing::XmlParser(svg).parse();
    ASSERT_TRUE(doc.ok) << stem << ": " << doc.error;
    EXPECT_EQ(doc.root.name, "svg");
    const Rgb8 png = read_rgb8(out / (std::string(stem) + ".png"));
    EXPECT_TRUE(png.error.empty()) << stem << ": " << png.error;
    EXPECT_GT(png.width, 200) << stem;
    if (std::string(stem) != "path_topdown") {
      for (const std::string& m : names) EXPECT_GE(count(svg, ">" + m + "<"), 1) << stem << " legend " << m;
    }
  }
  // One curve per method, named by it (|ω| and |α|), and one group of view
  // arrows per method on the shared position curve (top-down).
  auto named_elements = [&](const char* stem, const char* tag, const std::string& cls) {
    const auto doc =
        pathcast::plot::testing::XmlParser(read_bytes(out / (std::string(stem) + ".svg"))).parse();
    std::vector<std::string> found;
    for (const auto* e : doc.root.find_all(tag))
      if (e->attr("class") == cls) found.push_back(e->attr("data-name"));
    return found;
  };
  EXPECT_EQ(named_elements("angular_speed", "polyline", "series"), names);
  EXPECT_EQ(named_elements("angular_accel", "polyline", "series"), names);
  EXPECT_EQ(named_elements("path_topdown", "g", "arrows"),
            std::vector<std::string>({"slerp view", "squad view", "squad-uniform view"}));

  // 5. Resume: the same command renders and composes nothing, and keeps
  //    the frames byte for byte.
  const std::string before = read_bytes(out / "compare" / "frame_0005.png");
  const RunResult again = run_pathcast(args);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(count(again.err, ": 0 frames to render"), 3) << again.err;
  EXPECT_NE(again.err.find("composing 0 frames"), std::string::npos) << again.err;
  EXPECT_EQ(read_bytes(out / "compare" / "frame_0005.png"), before);
}

TEST_F(CompareCli, UsageAndInputErrors) {
  const std::string path = path_file_.string(), out = (dir_ / "out").string();
  RunResult r = run_pathcast({"compare", scene_file().string(), path, "-o", out, "--methods", "slerp,sqad"});
  EXPECT_EQ(r.status, 64) << r.err;
  EXPECT_NE(r.err.find("sqad"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("slerp, squad, squad-uniform"), std::string::npos) << r.err;

  r = run_pathcast({"compare", scene_file().string(), path, "-o", out, "--methods", "squad,squad"});
  EXPECT_EQ(r.status, 64) << r.err;
  EXPECT_NE(r.err.find("two or more"), std::string::npos) << r.err;

  r = run_pathcast({"compare", (dir_ / "no_such_scene.yaml").string(), path, "-o", out});
  EXPECT_EQ(r.status, 66) << r.err;
  EXPECT_NE(r.err.find("no_such_scene.yaml"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out)) << "nothing is written before the inputs are checked";
}

}  // namespace
