#include "run_pathcast.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace pathcast::testing {

std::string read_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string scratch_dir() {
  // One directory per test process, removed when it exits.
  struct Scratch {
    std::filesystem::path dir =
        std::filesystem::path(PATHCAST_BINARY_DIR) / "tests" / "cli" / "scratch" / std::to_string(::getpid());
    Scratch() { std::filesystem::create_directories(dir); }
    ~Scratch() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  };
  static const Scratch scratch;
  return scratch.dir.string();
}

pid_t spawn_pathcast(const std::vector<std::string>& args, const std::string& out_path,
                     const std::string& err_path, char* const* envp) {
  const char* exe = std::getenv("PATHCAST_EXE");
  if (!exe || !*exe) throw std::runtime_error("PATHCAST_EXE is not set (run the tests through ctest)");
  std::vector<std::string> argv_text{exe};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe, &actions, nullptr, argv.data(), envp ? envp : environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error(std::string("cannot run ") + exe);
  return pid;
}

RunResult run_pathcast(const std::vector<std::string>& args, const std::string& stdout_path) {
  static std::atomic<int> counter{0};
  const std::string base = scratch_dir() + "/run" + std::to_string(counter++);
  const std::string out_path = stdout_path.empty() ? base + ".out" : stdout_path, err_path = base + ".err";
  const pid_t pid = spawn_pathcast(args, out_path, err_path);
  int wstatus = 0;
  while (::waitpid(pid, &wstatus, 0) < 0) {
  }
  RunResult r;
  r.status = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 128 + WTERMSIG(wstatus);
  if (stdout_path.empty()) {
    r.out = read_bytes(out_path);
    std::filesystem::remove(out_path);
  }
  r.err = read_bytes(err_path);
  std::filesystem::remove(err_path);
  return r;
}

std::string video_codec(const std::filesystem::path& video) {
  const std::string cmd =
      "ffprobe -v error -select_streams v:0 -show_entries stream=codec_name -of csv=p=0 '" + video.string() +
      "' 2>&1";
  std::string out;
  if (std::FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    ::pclose(p);
  }
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t nl = text.find('\n', start);
    if (nl == std::string::npos) {
      out.push_back(text.substr(start));
      break;
    }
    out.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  return out;
}

}  // namespace pathcast::testing
