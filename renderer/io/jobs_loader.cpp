#include "io/jobs_loader.h"

#include <array>
#include <filesystem>
#include <map>

#include "io/aov_list.h"
#include "io/scene_loader.h"
#include "io/yaml_map.h"
#include "io/yaml_suggest.h"

namespace pathcast::io {

namespace {

constexpr std::string_view kWhatFile = "a jobs file (a YAML map starting with 'batch: 1')";
constexpr std::array<std::string_view, 3> kTopKeys = {"batch", "defaults", "jobs"};
// docs/formats.md#jobs: the render options by their long names without dashes.
constexpr std::array<std::string_view, 13> kOptionKeys = {
    "width", "height", "spp",  "integrator", "orientation", "position", "frames",
    "png",   "exr",    "aovs", "denoise",    "video-codec", "crf"};
constexpr std::array<std::string_view, 18> kJobKeys = {
    "name",        "scene",    "path",   "output", "video", "width", "height",  "spp",         "integrator",
    "orientation", "position", "frames", "png",    "exr",   "aovs",  "denoise", "video-codec", "crf"};
// docs/outputs.md#video (the same names as --video-codec, output/video_codec.h).
constexpr std::array<std::string_view, 5> kVideoCodecNames = {"h264", "h265", "vp9", "av1", "prores"};
constexpr std::array<std::string_view, 5> kIntegratorNames = {"shaded", "ao", "normals", "depth", "albedo"};
constexpr std::array<std::string_view, 3> kOrientationNames = {"slerp", "squad", "squad-uniform"};
constexpr std::array<std::string_view, 3> kPositionNames = {"linear", "bezier", "lagrange"};

template <class T>
Located<T> located(const YamlNode& n, T value) {
  return Located<T>{std::move(value), n.mark(), n.field()};
}

int read_int_in(const YamlNode& n, std::int64_t lo, std::int64_t hi, const std::string& what) {
  return static_cast<int>(
      n.integer([&](std::int64_t v) { return v >= lo && v <= hi; },
                what + " (a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) + ")"));
}

// The options of `m` (the defaults, or a job, whose other keys are read elsewhere).
JobOptions read_options(const YamlMap& m) {
  JobOptions o;
  if (auto v = m.find("width"))
    o.width = located(*v, read_int_in(*v, 1, kMaxImageSide, "an image width in pixels"));
  if (auto v = m.find("height"))
    o.height = located(*v, read_int_in(*v, 1, kMaxImageSide, "an image height in pixels"));
  if (auto v = m.find("spp"))
    o.spp = located(*v, read_int_in(*v, 1, kMaxSpp, "a number of samples per pixel"));
  if (auto v = m.find("integrator"))
    o.integrator = located(*v, *scene::parse_integrator(kIntegratorNames[v->choice(kIntegratorNames)]));
  if (auto v = m.find("orientation")) {
    // c2-spline is not accepted here yet (docs/formats.md#render-options-in-a-jobs-file).
    if (v->is_scalar() && v->yaml().Scalar() == "c2-spline")
      v->fail(
          "'c2-spline' is not available yet in this version of pathcast: expected slerp, squad or "
          "squad-uniform");
    o.orientation =
        located(*v, *path::parse_orientation_method(kOrientationNames[v->choice(kOrientationNames)]));
  }
  if (auto v = m.find("position"))
    o.position = located(*v, *path::parse_position_method(kPositionNames[v->choice(kPositionNames)]));
  if (auto v = m.find("frames")) {
    constexpr std::string_view kRange = "a frame range such as 0-99, 0-99:2, 0..9 or 1,5,10-20";
    if (!v->is_scalar() || v->text().empty()) v->fail_expected(kRange);
    o.frames = located(*v, v->text());
  }
  if (auto v = m.find("png")) o.png = located(*v, v->boolean());
  if (auto v = m.find("exr")) o.exr = located(*v, v->boolean());
  if (auto v = m.find("aovs")) o.aovs = located(*v, read_aov_list(*v));
  if (auto v = m.find("denoise")) o.denoise = located(*v, v->boolean());
  if (auto v = m.find("video-codec"))
    o.video_codec = located(*v, std::string(kVideoCodecNames[v->choice(kVideoCodecNames)]));
  // The codec's own range is checked by the batch command, which knows the codec.
  if (auto v = m.find("crf")) o.crf = located(*v, read_int_in(*v, 0, 63, "a video CRF"));
  return o;
}

// A job name becomes part of file names (summaries, logs on a farm): a
// plain token, no separators, no leading dot or dash.
bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
         c == '-';
}

std::string read_name(const YamlNode& n) {
  const std::string expected =
      "a job name: letters, digits, '.', '_' and '-', starting with a letter or digit, "
      "at most " +
      std::to_string(kMaxJobNameLength) + " characters";
  if (!n.is_scalar()) n.fail_expected(expected);
  const std::string name = n.text();
  bool ok = !name.empty() && name.size() <= kMaxJobNameLength && is_name_char(name[0]) && name[0] != '.' &&
            name[0] != '-' && name[0] != '_';
  for (char c : name) ok = ok && is_name_char(c);
  if (!ok) n.fail_expected(expected);
  return name;
}

// A file name as written, resolved against the jobs file's directory.
Located<std::string> read_file_name(const YamlNode& n, const std::filesystem::path& base,
                                    std::string_view what) {
  const std::string expected = std::string(what) + " (relative to the jobs file)";
  if (!n.is_scalar()) n.fail_expected(expected);
  const std::string written = n.text();
  if (written.empty()) n.fail_expected(expected);
  std::filesystem::path p(written);
  if (p.is_relative()) p = base / p;
  return located(n, p.lexically_normal().string());
}

JobSpec read_job(const YamlNode& node, const std::filesystem::path& base) {
  const YamlMap m(node, kJobKeys);
  JobSpec job;
  job.where = node.mark();
  job.field = node.field();
  const YamlNode name = m.get("name");
  job.name = located(name, read_name(name));
  job.scene = read_file_name(m.get("scene"), base, "a scene file name");
  job.path = read_file_name(m.get("path"), base, "a camera path file name");
  job.output = read_file_name(m.get("output"), base, "an output pattern such as out/frame_####.png");
  if (auto v = m.find("video"))
    job.video = read_file_name(*v, base, "a video file name such as out/orbit.mp4");
  job.options = read_options(m);
  return job;
}

// The top-level map must be a jobs file; say so plainly when it is another
// pathcast file (a scene or camera path given by mistake).
void require_tag(const YamlNode& root) {
  bool scene = false, path = false;
  for (auto it = root.yaml().begin(); it != root.yaml().end(); ++it) {
    if (!it->first.IsScalar()) continue;
    if (it->first.Scalar() == "batch") return;
    scene = scene || it->first.Scalar() == "scene";
    path = path || it->first.Scalar() == "camera-path";
  }
  std::string message = "missing 'batch: 1': expected " + std::string(kWhatFile);
  if (scene) message += "; this looks like a scene file";
  if (path) message += "; this looks like a camera path file";
  throw_data_error(root.mark(), message);
}

}  // namespace

namespace {

// Every field of JobOptions, for merge_options: a new option is one more entry.
constexpr std::tuple kOptionFields{
    &JobOptions::width,       &JobOptions::height,   &JobOptions::spp,     &JobOptions::integrator,
    &JobOptions::orientation, &JobOptions::position, &JobOptions::frames,  &JobOptions::png,
    &JobOptions::exr,         &JobOptions::aovs,     &JobOptions::denoise, &JobOptions::video_codec,
    &JobOptions::crf,
};

}  // namespace

JobOptions merge_options(const JobOptions& base, const JobOptions& over) {
  JobOptions out = base;
  std::apply([&](auto... field) { ((over.*field ? void(out.*field = over.*field) : void()), ...); },
             kOptionFields);
  return out;
}

JobsFile read_jobs(const YamlDocument& doc, Diagnostics& diagnostics) {
  (void)diagnostics;  // no jobs field warns yet; kept for symmetry with the other loaders
  const YamlNode root = doc.root_map(kWhatFile);
  require_tag(root);
  const YamlMap top(root, kTopKeys);
  top.get("batch").integer([](std::int64_t v) { return v == 1; },
                           "1 (the jobs file version this pathcast reads)");

  JobsFile out;
  out.file = doc.file();
  if (auto d = top.find("defaults")) out.defaults = read_options(YamlMap(*d, kOptionKeys));

  const YamlNode jobs = top.get("jobs");
  const std::string expected = "a non-empty list of jobs (maps with name, scene, path, output)";
  if (!jobs.is_list()) jobs.fail_expected(expected);
  const std::vector<YamlNode> items = jobs.items();
  if (items.empty()) jobs.fail_expected(expected);
  if (items.size() > kMaxJobs)
    jobs.fail("expected at most " + std::to_string(kMaxJobs) + " jobs, found " +
              std::to_string(items.size()));

  const std::filesystem::path base = std::filesystem::path(doc.file()).parent_path();
  std::map<std::string, SourceMark> names;
  out.jobs.reserve(items.size());
  for (const YamlNode& item : items) {
    JobSpec job = read_job(item, base);
    const auto [it, fresh] = names.emplace(job.name.value, job.name.where);
    if (!fresh)
      throw_data_error(job.name.where, job.name.field + ": duplicate job name '" + job.name.value +
                                           "' (first given at line " + std::to_string(it->second.line) +
                                           ", column " + std::to_string(it->second.column) +
                                           "): expected a name no other job has");
    out.jobs.push_back(std::move(job));
  }
  return out;
}

JobsFile parse_jobs(std::string_view text, const std::string& display_name, Diagnostics& diagnostics) {
  return read_jobs(YamlDocument::parse(text, display_name), diagnostics);
}

JobsFile load_jobs(const std::string& file, Diagnostics& diagnostics) {
  return read_jobs(YamlDocument::load_file(file), diagnostics);
}

}  // namespace pathcast::io
