// Resume is the default (docs/outputs.md#resume): complete frames are skipped, a frame
// deleted in between is rendered again, --force re-renders, stale
// temporaries of the run's frames are removed, and SIGINT/SIGTERM stop
// after the current frame with 130/143 and leave only complete frames.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "render_images.h"
#include "run_pathcast.h"

namespace {

namespace fs = std::filesystem;
using namespace pathcast::testing;

const std::string kOrbit = (kSource / "paths" / "orbit.yaml").string();

int count_progress_lines(const std::string& err) {
  int n = 0;
  for (const auto& l : pathcast::testing::lines_of(err)) n += l.rfind("frame ", 0) == 0;
  return n;
}

// The inode of a file: a rewrite (temporary + rename) gives a new one.
ino_t inode(const fs::path& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 ? st.st_ino : 0;
}

TEST(RenderResume, SkipsCompleteFramesRerendersMissingOnesAndForce) {
  const fs::path dir = fresh_dir("resume");
  const std::vector<std::string> args = {
      "render",   kScene, kOrbit,     "-o", (dir / "f_####.exr").string(), "--png", "--width", "48",
      "--height", "27",   "--frames", "0-4"};
  auto render = [&](std::vector<std::string> extra = {}) {
    std::vector<std::string> a = args;
    a.insert(a.end(), extra.begin(), extra.end());
    return run_pathcast(a);
  };
  auto first = render();
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_EQ(count_progress_lines(first.err), 5);
  EXPECT_EQ(list_dir(dir).size(), 10u);
  const ino_t before = inode(dir / "f_0001.exr");

  // Everything complete: nothing is rendered (and no scene is built).
  auto second = render();
  ASSERT_EQ(second.status, 0) << second.err;
  EXPECT_EQ(count_progress_lines(second.err), 0) << second.err;
  EXPECT_NE(second.err.find("5 of 5 frames already complete"), std::string::npos) << second.err;
  EXPECT_EQ(inode(dir / "f_0001.exr"), before);
  EXPECT_EQ(render({"--skip-existing"}).status, 0);
  EXPECT_EQ(inode(dir / "f_0001.exr"), before);

  // A frame is complete only with all its files: losing one format re-renders it.
  fs::remove(dir / "f_0003.png");
  auto third = render();
  ASSERT_EQ(third.status, 0) << third.err;
  EXPECT_EQ(count_progress_lines(third.err), 1) << third.err;
  EXPECT_NE(third.err.find("frame 1/1 "), std::string::npos) << third.err;
  EXPECT_TRUE(fs::exists(dir / "f_0003.png"));
  EXPECT_EQ(inode(dir / "f_0001.exr"), before);

  auto forced = render({"--force"});
  ASSERT_EQ(forced.status, 0) << forced.err;
  EXPECT_EQ(count_progress_lines(forced.err), 5) << forced.err;
  EXPECT_NE(inode(dir / "f_0001.exr"), before);
  EXPECT_EQ(list_dir(dir).size(), 10u);

  EXPECT_EQ(render({"--force", "--skip-existing"}).status, 64);
}

TEST(RenderResume, RemovesStaleTemporariesOfItsOwnFramesOnly) {
  const fs::path dir = fresh_dir("stale");
  // Left by an interrupted run (atomic_file.h names them .NAME.tmp-PID-N).
  pathcast::testing::write_text(dir / ".f_0002.png.tmp-99999-0", "half a frame");
  pathcast::testing::write_text(dir / ".f_0050.png.tmp-99999-1", "another shard's frame in flight");
  const auto r = run_pathcast({"render", kScene, kOrbit, "-o", (dir / "f_####.png").string(), "--width", "32",
                               "--height", "18", "--frames", "0-3", "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(list_dir(dir), (std::vector<std::string>{".f_0050.png.tmp-99999-1", "f_0000.png", "f_0001.png",
                                                     "f_0002.png", "f_0003.png"}));
}

int wait_status(pid_t pid) {
  int w = 0;
  while (::waitpid(pid, &w, 0) < 0) {
  }
  return WIFEXITED(w) ? WEXITSTATUS(w) : 128 + WTERMSIG(w);
}

// Signals a run once its first frame is on disk; returns the exit status.
int interrupt_run(const std::vector<std::string>& args, const fs::path& dir, int sig, const fs::path& err) {
  const pid_t pid = spawn_pathcast(args, "/dev/null", err.string());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(dir / "f_0000.png") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, sig);
  return wait_status(pid);
}

TEST(RenderResume, SignalsStopAfterTheCurrentFrameAndResume) {
  const fs::path dir = fresh_dir("signals");
  const fs::path err = dir.parent_path() / "signals.err";
  // 145 frames of the atrium: far longer than it takes to send the signal.
  const std::vector<std::string> args = {"render",
                                         (kSource / "scenes" / "atrium.yaml").string(),
                                         (kSource / "paths" / "atrium.yaml").string(),
                                         "-o",
                                         (dir / "f_####.png").string(),
                                         "--width",
                                         "160",
                                         "--height",
                                         "90"};
  for (const int sig : {SIGINT, SIGTERM}) {
    EXPECT_EQ(interrupt_run(args, dir, sig, err), 128 + sig) << pathcast::testing::read_bytes(err);
    EXPECT_NE(pathcast::testing::read_bytes(err).find("interrupted"), std::string::npos);
    const auto files = list_dir(dir);
    ASSERT_FALSE(files.empty());
    EXPECT_LT(files.size(), 145u) << "stopped early";
    for (const auto& f : files) {
      EXPECT_EQ(f.find(".tmp-"), std::string::npos) << "temporary left behind: " << f;
      EXPECT_TRUE(pathcast::testing::read_image(dir / f).ok()) << f << " is not a complete frame";
    }
    // Resuming skips exactly the complete frames.
    const int done = static_cast<int>(files.size());
    std::vector<std::string> resume = args;
    resume.insert(resume.end(), {"--frames", "0-" + std::to_string(done)});
    const auto r = run_pathcast(resume);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(
        r.err.find(std::to_string(done) + " of " + std::to_string(done + 1) + " frames already complete"),
        std::string::npos)
        << r.err;
    EXPECT_EQ(count_progress_lines(r.err), 1) << r.err;
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
}

}  // namespace
