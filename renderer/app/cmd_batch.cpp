// pathcast batch JOBS.yaml: many scene × path jobs in one run (docs/cli.md
// "Jobs file for batch"), resumable, shardable over a farm's array tasks.
//
// 1. the command line (64) and the jobs file (65/66, io/jobs_loader.h);
// 2. every job's scene and path files, frames and outputs (batch_plan.h) —
//    all before anything renders;
// 3. the owned frames of all jobs, each scene built once (batch_run.h);
// 4. the summary on stderr and as JSON (batch_summary.h).
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "app/batch_plan.h"
#include "app/batch_run.h"
#include "app/batch_summary.h"
#include "app/check_gate.h"
#include "app/commands.h"
#include "app/render_options.h"
#include "base/error.h"
#include "io/jobs_loader.h"

namespace pathcast::app {

namespace {

struct BatchCommandOptions {
  std::string jobs, summary;
  bool encode_only = false;
  RenderOptions r;
  CheckGate check;
};

// --check: every job's path against its scene, before anything renders;
// each scene is built once for its jobs. True when all are clear.
bool check_jobs(const BatchPlan& plan, const CheckGate& gate) {
  std::map<std::string, std::unique_ptr<render::EmbreeScene>> scenes;
  bool clear = true;
  for (const BatchJob& job : plan.jobs) {
    auto& scene = scenes[job.scene_key];
    if (!scene) scene = std::make_unique<render::EmbreeScene>(plan.scenes.at(job.scene_key));
    clear &= passes_check(gate, *scene, job.request.camera, "job '" + job.name + "'");
  }
  return clear;
}

int run_batch_command(const BatchCommandOptions& o) {
  const RenderOptions& r = o.r;
  // 1. The command line alone.
  RunSettings run;
  run.threads = threads_option(r);
  run.quiet = r.quiet;
  if (o.encode_only) {
    if (shard_option(r))
      throw_usage_error(
          "--encode-only encodes every job's video once, after all shards: it takes no --shard");
    if (frames_option(r))
      throw_usage_error("--encode-only encodes every frame of each video: it takes no --frames");
    if (r.no_output) throw_usage_error("--encode-only encodes existing frames; --no-output has none");
  }
  validate_check_options(o.check);
  // A codec given here wins over every job's, so its CRF range is known now.
  if (!r.video_codec.empty()) video_option(r);

  // 2. The jobs file, then every job's inputs and outputs.
  io::Diagnostics diagnostics;
  const io::JobsFile file = io::load_jobs(o.jobs, diagnostics);
  diagnostics.print(stderr);
  BatchSettings settings;
  settings.cli = &r;
  settings.environment = scheduler_environment();
  settings.encode_only = o.encode_only;
  const BatchPlan plan = plan_batch(file, settings);
  if (o.check.enabled && !check_jobs(plan, o.check)) return kCheckFailed;  // nothing written, no summary

  // 3. The work.
  const BatchResult result = o.encode_only ? encode_batch(plan, run) : run_batch(plan, run);
  int status = result.exit_status();
  if (result.stop_signal != 0)
    std::fprintf(stderr, "pathcast: interrupted: run the same command again to resume\n");

  // 4. The summary.
  if (!r.quiet) std::fprintf(stderr, "pathcast: %s\n", summary_line(plan, result).c_str());
  const std::filesystem::path summary = o.summary.empty()
                                            ? default_summary_path(o.jobs, plan.shard, o.encode_only)
                                            : std::filesystem::path(o.summary);
  try {
    write_summary(summary, summary_json(plan, result, o.encode_only ? "encode-only" : "render"));
  } catch (const Error& e) {
    std::fprintf(stderr, "pathcast: %s\n", e.formatted().c_str());
    if (status == 0) status = static_cast<int>(e.code());
  }
  return status;
}

void define_batch(CLI::App* sub, BatchCommandOptions& o) {
  sub->add_option("JOBS", o.jobs, "jobs file (YAML, 'batch: 1'; see jobs/example.yaml)")->required();
  add_image_options(*sub, o.r);
  add_frame_options(*sub, o.r);
  add_video_options(*sub, o.r);
  sub->add_flag(
      "--encode-only", o.encode_only,
      "encode every job's video from its existing frames (once all shards are done); render nothing");
  add_check_options(*sub, o.check);
  sub->add_option(
      "--summary", o.summary,
      "write the JSON summary here (default: beside the jobs file, <stem>.summary.json; "
      "<stem>.summary.shard-I-of-N.json for a shard, <stem>.summary.encode.json with --encode-only)");
  sub->footer(
      "Options given here override every job and the file's defaults; --frames replaces every job's frames.\n"
      "Resume is the default: frames whose files all exist are skipped (--force re-renders), so a batch\n"
      "killed at any moment is finished by running the same command again.\n"
      "\n"
      "Shards: --shard I/N (or, without it, SLURM_ARRAY_TASK_ID with SLURM_ARRAY_TASK_COUNT or _MIN/_MAX,\n"
      "or JOB_COMPLETION_INDEX with PATHCAST_SHARDS) renders every N-th (job, frame) pair of the whole\n"
      "batch from the I-th. A shard encodes no video: run --encode-only once after all shards.\n"
      "\n"
      "A job that fails (its outputs cannot be written, its scene does not build, its video fails) does\n"
      "not stop the others.\n"
      "\n"
      "Exit status: 1 --check found a job's path not clear (nothing rendered or written); else 0 if\n"
      "every job succeeded; otherwise the exit status of the first failed job in file order:\n"
      "  64 bad command line, 65 bad jobs/scene/path data, 66 input file missing (with --encode-only:\n"
      "  a frame of a video is missing), 73 output cannot be written (also ffmpeg failing),\n"
      "  130/143 interrupted by SIGINT/SIGTERM (complete frames kept, temporaries removed).\n");
}

}  // namespace

const DefineCommand kDefineBatch = define_command<BatchCommandOptions, define_batch, run_batch_command>;

}  // namespace pathcast::app
