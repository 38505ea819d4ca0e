#include "batch_support.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <stdexcept>

extern char** environ;

namespace pathcast::testing {

namespace fs = std::filesystem;

namespace {

bool is_scheduler_variable(const std::string& entry) {
  for (const char* name : {"SLURM_ARRAY_", "JOB_COMPLETION_INDEX=", "PATHCAST_SHARDS="})
    if (entry.rfind(name, 0) == 0) return true;
  return false;
}

std::vector<std::string> environment(const EnvOverrides& env) {
  std::vector<std::string> out;
  for (char** e = environ; *e; ++e) {
    const std::string entry(*e);
    const std::string name = entry.substr(0, entry.find('='));
    if (!is_scheduler_variable(entry) && !env.count(name)) out.push_back(entry);
  }
  for (const auto& [name, value] : env) out.push_back(name + "=" + value);
  return out;
}

bool is_temporary(const std::string& name) {
  return name.size() > 1 && name[0] == '.' && name.find(".tmp-") != std::string::npos;
}
bool is_frame(const fs::path& p) { return p.extension() == ".png" || p.extension() == ".exr"; }

pid_t spawn(const std::vector<std::string>& args, const std::string& out, const std::string& err,
            const EnvOverrides& env) {
  std::vector<std::string> env_text = environment(env);
  std::vector<char*> envp;
  for (auto& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);
  return spawn_pathcast(args, out, err, envp.data());
}

}  // namespace

fs::path batch_dir(const std::string& name) {
  const fs::path dir = fs::path(scratch_dir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string job_entry(const std::string& name, const std::string& output, const std::string& more,
                      const std::string& scene, const std::string& path) {
  return "  - {name: " + name + ", scene: " + scene + ", path: " + path + ", output: " + output +
         (more.empty() ? "" : ", " + more) + "}\n";
}

std::string jobs_file(const std::string& defaults, const std::vector<std::string>& jobs) {
  std::string text = "batch: 1\ndefaults: {" + defaults + "}\njobs:\n";
  for (const std::string& job : jobs) text += job;
  return text;
}

fs::path write_jobs(const fs::path& dir, const std::string& body) {
  std::string text = body;
  const std::string src = PATHCAST_SOURCE_DIR;
  for (std::size_t at; (at = text.find("@SRC@")) != std::string::npos;) text.replace(at, 5, src);
  const fs::path file = dir / "jobs.yaml";
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

fs::path run_jobs(const std::string& name, const std::string& jobs) {
  const fs::path dir = batch_dir(name);
  const auto r = run_batch_env({"batch", write_jobs(dir, jobs).string(), "--quiet"});
  EXPECT_EQ(r.status, 0) << r.err;
  return dir;
}

RunResult run_batch_env(const std::vector<std::string>& args, const EnvOverrides& env) {
  static int counter = 0;
  const std::string base = scratch_dir() + "/batch_run" + std::to_string(counter++);
  const pid_t pid = spawn(args, base + ".out", base + ".err", env);
  RunResult r;
  r.status = wait_exit_status(pid);
  r.out = read_bytes(base + ".out");
  r.err = read_bytes(base + ".err");
  fs::remove(base + ".out");
  fs::remove(base + ".err");
  return r;
}

pid_t spawn_pathcast(const std::vector<std::string>& args, const fs::path& err, const EnvOverrides& env) {
  return spawn(args, "/dev/null", err.string(), env);
}

int wait_exit_status(pid_t pid) {
  int w = 0;
  while (::waitpid(pid, &w, 0) < 0) {
  }
  return WIFEXITED(w) ? WEXITSTATUS(w) : 128 + WTERMSIG(w);
}

std::map<std::string, std::string> final_files(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    if (is_temporary(name) || name.find(".summary") != std::string::npos || name == "jobs.yaml") continue;
    out[fs::relative(e.path(), dir).string()] = read_bytes(e.path());
  }
  return out;
}

int count_frames(const fs::path& dir) {
  int n = 0;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (is_frame(it->path()) && !is_temporary(it->path().filename().string())) ++n;
  return n;
}

std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (is_temporary(e.path().filename().string())) out.push_back(fs::relative(e.path(), dir).string());
  return out;
}

nlohmann::json read_json(const fs::path& file) {
  try {
    return nlohmann::json::parse(read_bytes(file));
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot read JSON " + file.string() + ": " + e.what());
  }
}

}  // namespace pathcast::testing
