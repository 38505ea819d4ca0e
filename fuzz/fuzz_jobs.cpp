// Fuzz target: jobs file text -> io::parse_jobs (docs/formats.md#jobs, io/jobs_loader.h).
//
// Bad text must be rejected with a one-line pathcast::Error pointing into the
// text. A jobs file the loader accepts must keep its promises: at least one
// job and at most kMaxJobs, unique names that are file-name tokens, non-empty
// scene, path and output, options in their ranges, every kept place inside
// the text with a field name, merge_options taking the job's value where it
// has one; and the same text must read the same twice.
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <string_view>

#include "fuzz_check.h"
#include "fuzz_loader.h"
#include "io/diagnostics.h"
#include "io/jobs_loader.h"
#include "io/scene_loader.h"

namespace {

using namespace pathcast;

std::string_view g_text;

// A place kept for a later message: 1-based, inside the text.
void check_place(const SourceMark& m, const std::string& what) {
  PATHCAST_FUZZ_CHECK(m.line >= 1 && m.column >= 1, what + ": no place");
  int line = 1;
  for (char c : g_text) line += c == '\n';
  PATHCAST_FUZZ_CHECK(m.line <= line, what + ": place after the end of the text");
}

template <class T>
void check_located(const io::Located<T>& v, const std::string& what) {
  check_place(v.where, what);
  PATHCAST_FUZZ_CHECK(!v.field.empty(), what + ": no field name");
  PATHCAST_FUZZ_CHECK(v.field.find('\n') == std::string::npos, what + ": field name on two lines");
}

void check_options(const io::JobOptions& o, const std::string& at) {
  if (o.width) {
    check_located(*o.width, at + ".width");
    PATHCAST_FUZZ_CHECK(o.width->value >= 1 && o.width->value <= io::kMaxImageSide, at + ": width");
  }
  if (o.height) {
    check_located(*o.height, at + ".height");
    PATHCAST_FUZZ_CHECK(o.height->value >= 1 && o.height->value <= io::kMaxImageSide, at + ": height");
  }
  if (o.spp) {
    check_located(*o.spp, at + ".spp");
    PATHCAST_FUZZ_CHECK(o.spp->value >= 1 && o.spp->value <= io::kMaxSpp, at + ": spp");
  }
  if (o.integrator) check_located(*o.integrator, at + ".integrator");
  if (o.orientation) check_located(*o.orientation, at + ".orientation");
  if (o.position) check_located(*o.position, at + ".position");
  if (o.frames) check_located(*o.frames, at + ".frames");
  if (o.png) check_located(*o.png, at + ".png");
  if (o.exr) check_located(*o.exr, at + ".exr");
}

bool name_token(const std::string& n) {
  if (n.empty() || n.size() > io::kMaxJobNameLength) return false;
  auto ok = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
           c == '_' || c == '-';
  };
  for (char c : n)
    if (!ok(c)) return false;
  return n[0] != '.' && n[0] != '-' && n[0] != '_';
}

template <class T>
bool same_option(const std::optional<io::Located<T>>& a, const std::optional<io::Located<T>>& b) {
  return a.has_value() == b.has_value() && (!a || (a->value == b->value && a->where.line == b->where.line &&
                                                   a->where.column == b->where.column));
}

bool same_options(const io::JobOptions& a, const io::JobOptions& b) {
  return same_option(a.width, b.width) && same_option(a.height, b.height) && same_option(a.spp, b.spp) &&
         same_option(a.integrator, b.integrator) && same_option(a.orientation, b.orientation) &&
         same_option(a.position, b.position) && same_option(a.frames, b.frames) &&
         same_option(a.png, b.png) && same_option(a.exr, b.exr);
}

void check_jobs(const io::JobsFile& f) {
  PATHCAST_FUZZ_CHECK(!f.jobs.empty() && f.jobs.size() <= io::kMaxJobs, "number of jobs");
  check_options(f.defaults, "defaults");
  std::set<std::string> names;
  for (std::size_t i = 0; i < f.jobs.size(); ++i) {
    const io::JobSpec& j = f.jobs[i];
    const std::string at = "jobs[" + std::to_string(i) + "]";
    check_place(j.where, at);
    PATHCAST_FUZZ_CHECK(!j.field.empty(), at + ": no field name");
    check_located(j.name, at + ".name");
    PATHCAST_FUZZ_CHECK(name_token(j.name.value), at + ": name is not a file-name token: " + j.name.value);
    PATHCAST_FUZZ_CHECK(names.insert(j.name.value).second, at + ": duplicate name " + j.name.value);
    for (const auto* v : {&j.scene, &j.path, &j.output}) {
      check_located(*v, at + ".file");
      PATHCAST_FUZZ_CHECK(!v->value.empty(), at + ": an empty file name");
    }
    if (j.video) check_located(*j.video, at + ".video");
    check_options(j.options, at);
    // A job's own option wins over the default; an unset one falls back.
    const io::JobOptions merged = io::merge_options(f.defaults, j.options);
    PATHCAST_FUZZ_CHECK(
        same_option(merged.spp, j.options.spp ? j.options.spp : f.defaults.spp) &&
            same_option(merged.frames, j.options.frames ? j.options.frames : f.defaults.frames) &&
            same_option(merged.width, j.options.width ? j.options.width : f.defaults.width),
        at + ": merge_options does not take the job's value over the default");
  }
}

bool same(const io::JobsFile& a, const io::JobsFile& b) {
  if (a.jobs.size() != b.jobs.size() || !same_options(a.defaults, b.defaults)) return false;
  for (std::size_t i = 0; i < a.jobs.size(); ++i) {
    const io::JobSpec &p = a.jobs[i], &q = b.jobs[i];
    if (p.name.value != q.name.value || p.scene.value != q.scene.value || p.path.value != q.path.value ||
        p.output.value != q.output.value || p.video.has_value() != q.video.has_value() ||
        !same_options(p.options, q.options))
      return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  g_text = text;
  io::Diagnostics diagnostics;
  const auto jobs = pathcast::fuzz::load("parse_jobs", text,
                                         [&] { return io::parse_jobs(text, "fuzz/jobs.yaml", diagnostics); });
  pathcast::fuzz::check_warnings(diagnostics, false);
  if (!jobs) return 0;
  check_jobs(*jobs);
  io::Diagnostics again;
  PATHCAST_FUZZ_CHECK(same(*jobs, io::parse_jobs(text, "fuzz/jobs.yaml", again)),
                      "the same text read twice gave two jobs files");
  return 0;
}
