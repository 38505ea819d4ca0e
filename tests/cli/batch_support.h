// Helpers for the `pathcast batch` tests: jobs files in the scratch
// directory, runs with a chosen environment (scheduler variables), runs in
// the background (to signal them), and the frame files of a directory tree.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_pathcast.h"

namespace pathcast::testing {

// A fresh directory under the scratch directory.
std::filesystem::path batch_dir(const std::string& name);

// The scene and the path most batch tests render ("@SRC@" as in write_jobs).
inline constexpr const char* kJobScene = "@SRC@/scenes/primitives.yaml";
inline constexpr const char* kJobPath = "@SRC@/tests/data/render/short.yaml";

// One entry of a jobs file's list: the job's name, scene, path and output,
// then `more` keys of its map (e.g. "integrator: normals, frames: 1-2").
std::string job_entry(const std::string& name, const std::string& output, const std::string& more = "",
                      const std::string& scene = kJobScene, const std::string& path = kJobPath);

// A jobs file: `batch: 1`, the defaults (the keys of a YAML flow map) and
// the entries of job_entry.
std::string jobs_file(const std::string& defaults, const std::vector<std::string>& jobs);

// Writes `dir`/jobs.yaml with every "@SRC@" in `body` replaced by the source
// directory; returns its path.
std::filesystem::path write_jobs(const std::filesystem::path& dir, const std::string& body);

using EnvOverrides = std::map<std::string, std::string>;

// Writes `jobs` into a fresh batch_dir(name) and runs `batch jobs.yaml
// --quiet` there, expecting exit 0; returns the directory.
std::filesystem::path run_jobs(const std::string& name, const std::string& jobs);

// Runs pathcast like run_pathcast, but with the scheduler variables
// (SLURM_ARRAY_*, JOB_COMPLETION_INDEX, PATHCAST_SHARDS) removed from the
// environment and then `env` set.
RunResult run_batch_env(const std::vector<std::string>& args, const EnvOverrides& env = {});

// Starts pathcast in the background (environment as above), stderr to `err`.
pid_t spawn_pathcast(const std::vector<std::string>& args, const std::filesystem::path& err,
                     const EnvOverrides& env = {});
int wait_exit_status(pid_t pid);  // exit status, or 128 + signal

// Every final file under `dir` (relative path → bytes); temporaries and
// summaries left out.
std::map<std::string, std::string> final_files(const std::filesystem::path& dir);
// The number of final frame files under `dir` (cheap enough to poll).
int count_frames(const std::filesystem::path& dir);
// Temporaries (".NAME.tmp-PID-N") under `dir`.
std::vector<std::string> temporaries(const std::filesystem::path& dir);

nlohmann::json read_json(const std::filesystem::path& file);

}  // namespace pathcast::testing
