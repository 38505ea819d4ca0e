#include "app/batch_summary.h"

#include <fmt/format.h>

#include "app/version.h"
#include "output/atomic_file.h"

namespace pathcast::app {

namespace {

bool interrupted(const BatchResult& result, const JobOutcome& o) {
  return result.stop_signal != 0 && o.exit_status == 0 && o.rendered + o.skipped < o.owned;
}

const char* status_of(const BatchResult& result, const JobOutcome& o) {
  if (o.exit_status != 0) return "failed";
  return interrupted(result, o) ? "interrupted" : "ok";
}

int count_failed(const BatchResult& result) {
  int n = 0;
  for (const JobOutcome& o : result.jobs) n += o.exit_status != 0;
  return n;
}

}  // namespace

nlohmann::json summary_json(const BatchPlan& plan, const BatchResult& result, const std::string& mode) {
  using nlohmann::json;
  json jobs = json::array();
  for (std::size_t j = 0; j < plan.jobs.size(); ++j) {
    const BatchJob& job = plan.jobs[j];
    const JobOutcome& o = result.jobs[j];
    json entry = {{"name", job.name},
                  {"status", status_of(result, o)},
                  {"exit_status", o.exit_status},
                  {"frames",
                   {{"owned", o.owned},
                    {"rendered", o.rendered},
                    {"skipped", o.skipped},
                    {"failed", o.failed},
                    {"remaining", o.owned - o.rendered - o.skipped - o.failed}}},
                  {"render_seconds", o.render_seconds},
                  {"video", job.video ? json(job.video->string()) : json(nullptr)},
                  {"video_encoded", o.video_encoded}};
    if (!o.error.empty()) entry["error"] = o.error;
    if (job.video && !o.video_encoded && !o.video_note.empty()) entry["video_note"] = o.video_note;
    jobs.push_back(std::move(entry));
  }
  const int owned = result.frames(&JobOutcome::owned), rendered = result.frames(&JobOutcome::rendered),
            skipped = result.frames(&JobOutcome::skipped), failed = result.frames(&JobOutcome::failed);
  return json{{"pathcast_version", PATHCAST_VERSION_STRING},
              {"jobs_file", plan.jobs_file},
              {"mode", mode},
              {"shard", {{"index", plan.shard.index}, {"count", plan.shard.count}, {"source", plan.shard.source}}},
              {"exit_status", result.exit_status()},
              {"interrupted", result.stop_signal != 0},
              {"seconds", result.seconds},
              {"scenes_built", result.scenes_built},
              {"jobs", {{"total", plan.jobs.size()}, {"failed", count_failed(result)}}},
              {"frames",
               {{"batch", plan.selected_total},
                {"owned", owned},
                {"rendered", rendered},
                {"skipped", skipped},
                {"failed", failed},
                {"remaining", owned - rendered - skipped - failed}}},
              {"job_results", std::move(jobs)}};
}

std::string summary_line(const BatchPlan& plan, const BatchResult& result) {
  const int failed_jobs = count_failed(result);
  std::string line = fmt::format("batch: {} job{} ({} ok, {} failed)", plan.jobs.size(),
                                 plan.jobs.size() == 1 ? "" : "s", plan.jobs.size() - failed_jobs, failed_jobs);
  if (plan.shard.count > 1) line += fmt::format(", shard {}/{}", plan.shard.index, plan.shard.count);
  line += fmt::format(", {} frames: {} rendered, {} skipped, {} failed", result.frames(&JobOutcome::owned),
                      result.frames(&JobOutcome::rendered), result.frames(&JobOutcome::skipped),
                      result.frames(&JobOutcome::failed));
  int videos = 0;
  for (const JobOutcome& o : result.jobs) videos += o.video_encoded;
  if (videos > 0) line += fmt::format(", {} video{} encoded", videos, videos == 1 ? "" : "s");
  line += fmt::format("; {} scene{} built; {:.2f}s", result.scenes_built, result.scenes_built == 1 ? "" : "s",
                      result.seconds);
  return line;
}

std::filesystem::path default_summary_path(const std::string& jobs_file, const Shard& shard, bool encode_only) {
  const std::filesystem::path file(jobs_file);
  std::string name = file.stem().string() + ".summary";
  if (encode_only)
    name += ".encode";
  else if (shard.count > 1)
    name += fmt::format(".shard-{}-of-{}", shard.index, shard.count);
  return file.parent_path() / (name + ".json");
}

void write_summary(const std::filesystem::path& file, const nlohmann::json& summary) {
  const std::string text = summary.dump(2) + "\n";
  output::write_file_atomically(
      file, std::span<const unsigned char>(reinterpret_cast<const unsigned char*>(text.data()), text.size()));
}

}  // namespace pathcast::app
