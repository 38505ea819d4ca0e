// A batch killed at any moment loses nothing (docs/outputs.md#resume, docs/cli.md#batch): after SIGKILL
// at several points every final file is a complete frame, and a rerun ends
// with the same bytes as an uninterrupted run. SIGTERM stops cleanly: exit
// 143, no temporaries, a summary that says so, and the rerun resumes.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "batch_support.h"

namespace {

namespace fs = std::filesystem;
using namespace pathcast::testing;

// Two jobs of 60 frames, on two scenes.
const std::string kJobs =
    jobs_file("width: 48, height: 27, spp: 1, frames: 0-59",
              {job_entry("orbit", "out/o/f_####.png", "", kJobScene, "@SRC@/paths/orbit.yaml"),
               job_entry("sphere", "out/s/f_####.png", "", "@SRC@/tests/data/jobs/inputs/sphere.yaml",
                         "@SRC@/paths/orbit.yaml")});
constexpr int kFrames = 120;

const std::map<std::string, std::string>& reference() {
  static const std::map<std::string, std::string> files = final_files(run_jobs("kill_reference", kJobs));
  return files;
}

// Starts the batch in `dir` and sends `sig` once `k` frame files exist.
// Returns the exit status, or -1 if the batch finished first.
int signal_after(const fs::path& dir, int k, int sig) {
  const pid_t pid =
      spawn_pathcast({"batch", (dir / "jobs.yaml").string()}, fs::path(dir.string() + ".err.txt"));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (count_frames(dir / "out") < k && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  ::kill(pid, sig);
  return wait_exit_status(pid);
}

}  // namespace

TEST(BatchSignals, SigkillAtAnyPointThenRerunGivesTheUninterruptedBytes) {
  ASSERT_EQ(reference().size(), static_cast<std::size_t>(kFrames));
  for (const int k : {1, 7, 59, 61, 100}) {
    SCOPED_TRACE("killed after frame file " + std::to_string(k));
    const fs::path dir = batch_dir("kill_" + std::to_string(k));
    write_jobs(dir, kJobs);
    const int status = signal_after(dir, k, SIGKILL);
    EXPECT_EQ(status, 128 + SIGKILL);
    // Every final name holds a complete frame: the reference's very bytes.
    const auto killed = final_files(dir);
    EXPECT_GE(killed.size(), static_cast<std::size_t>(k));
    for (const auto& [name, bytes] : killed) {
      const auto ref = reference().find(name);
      ASSERT_NE(ref, reference().end()) << name;
      EXPECT_EQ(bytes.size(), ref->second.size()) << name << " is truncated";
      EXPECT_TRUE(bytes == ref->second) << name << " differs";
    }
    const auto rerun = run_batch_env({"batch", (dir / "jobs.yaml").string(), "--quiet"});
    ASSERT_EQ(rerun.status, 0) << rerun.err;
    const auto s = read_json(dir / "jobs.summary.json");
    EXPECT_EQ(s["frames"]["skipped"], static_cast<int>(killed.size()));
    EXPECT_EQ(s["frames"]["rendered"], kFrames - static_cast<int>(killed.size()));
    EXPECT_TRUE(final_files(dir) == reference()) << "the resumed batch differs from an uninterrupted one";
    EXPECT_TRUE(temporaries(dir).empty()) << "stale temporaries left: " << temporaries(dir).front();
  }
}

TEST(BatchSignals, SigtermStopsCleanlyAndTheRerunResumes) {
  const fs::path dir = batch_dir("sigterm");
  write_jobs(dir, kJobs);
  EXPECT_EQ(signal_after(dir, 3, SIGTERM), 143);
  EXPECT_TRUE(temporaries(dir).empty()) << temporaries(dir).front();
  const auto s = read_json(dir / "jobs.summary.json");
  EXPECT_EQ(s["interrupted"], true);
  EXPECT_EQ(s["exit_status"], 143);
  const int done = static_cast<int>(final_files(dir).size());
  EXPECT_EQ(s["frames"]["rendered"], done);
  EXPECT_LT(done, kFrames) << "stopped early";
  EXPECT_EQ(s["frames"]["remaining"], kFrames - done);
  const auto rerun = run_batch_env({"batch", (dir / "jobs.yaml").string(), "--quiet"});
  ASSERT_EQ(rerun.status, 0) << rerun.err;
  EXPECT_EQ(read_json(dir / "jobs.summary.json")["frames"]["rendered"], kFrames - done);
  EXPECT_TRUE(final_files(dir) == reference());
}
