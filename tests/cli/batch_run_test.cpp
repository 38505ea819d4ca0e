// `pathcast batch` end to end (docs/cli.md#batch): each scene built once for all its
// jobs, frames equal to `render`'s, resume and --force, a failing job that
// does not stop the others, and the summary JSON.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "batch_support.h"

namespace {

namespace fs = std::filesystem;
using namespace pathcast::testing;

// Three jobs of 4, 2 and 4 frames on one scene (spelt two ways).
const std::string kThreeJobs =
    jobs_file("width: 48, height: 27, spp: 1",
              {job_entry("a", "out/a/f_####.png"),
               job_entry("b", "out/b/f_####.png", "integrator: normals, frames: 1-2"),
               job_entry("c", "out/c/f_####.exr", "png: true, orientation: slerp, spp: 2",
                         "@SRC@/scenes/../scenes/primitives.yaml")});

nlohmann::json summary_of(const fs::path& dir) { return read_json(dir / "jobs.summary.json"); }

}  // namespace

TEST(BatchRun, ThreeJobsOnOneSceneBuildItOnceAndTwoScenesTwice) {
  const fs::path dir = batch_dir("three_jobs");
  const fs::path jobs = write_jobs(dir, kThreeJobs);
  const auto r = run_batch_env({"batch", jobs.string(), "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto s = summary_of(dir);
  EXPECT_EQ(s["scenes_built"], 1);
  EXPECT_EQ(s["jobs"]["total"], 3);
  EXPECT_EQ(s["frames"]["rendered"], 10);
  EXPECT_EQ(s["exit_status"], 0);
  EXPECT_EQ(s["job_results"][1]["frames"]["owned"], 2);
  EXPECT_EQ(final_files(dir).size(), 4u + 2u + 8u);
  EXPECT_TRUE(fs::exists(dir / "out" / "b" / "f_0002.png"));
  EXPECT_FALSE(fs::exists(dir / "out" / "b" / "f_0000.png"));
  EXPECT_TRUE(fs::exists(dir / "out" / "c" / "f_0003.exr"));

  const fs::path two = batch_dir("two_scenes");
  write_jobs(two,
             kThreeJobs + job_entry("d", "out/d/f_####.png", "", "@SRC@/tests/data/jobs/inputs/sphere.yaml"));
  const auto r2 = run_batch_env({"batch", (two / "jobs.yaml").string(), "--no-output", "--quiet"});
  ASSERT_EQ(r2.status, 0) << r2.err;
  EXPECT_EQ(summary_of(two)["scenes_built"], 2);
  EXPECT_EQ(summary_of(two)["frames"]["rendered"], 14);
  EXPECT_FALSE(fs::exists(two / "out")) << "--no-output writes no frames";
}

TEST(BatchRun, FramesAreThoseOfRenderAndResumeSkipsThem) {
  const fs::path dir = batch_dir("resume");
  const fs::path jobs = write_jobs(dir, kThreeJobs);
  const auto first = run_batch_env({"batch", jobs.string()});
  ASSERT_EQ(first.status, 0) << first.err;
  // docs/cli.md#progress progress lines, counted over the whole batch, and the summary line.
  EXPECT_NE(first.err.find("frame 10/10 render "), std::string::npos) << first.err;
  EXPECT_NE(
      first.err.find("pathcast: batch: 3 jobs (3 ok, 0 failed), 10 frames: 10 rendered, 0 skipped, 0 failed"),
      std::string::npos)
      << first.err;

  // The same frames as `pathcast render` with the same settings, byte for byte.
  const fs::path single = batch_dir("resume_single");
  const auto r =
      run_batch_env({"render", kScene, kShort, "-o", (single / "f_####.exr").string(), "--png", "--width",
                     "48", "--height", "27", "--spp", "2", "--orientation", "slerp", "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto batch_files = final_files(dir / "out" / "c");
  EXPECT_EQ(batch_files, final_files(single));

  // Everything complete: nothing rendered, no scene built.
  const auto files = final_files(dir);
  const auto again = run_batch_env({"batch", jobs.string()});
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.err.find("10 of 10 frames already complete"), std::string::npos) << again.err;
  auto s = summary_of(dir);
  EXPECT_EQ(s["frames"]["skipped"], 10);
  EXPECT_EQ(s["frames"]["rendered"], 0);
  EXPECT_EQ(s["scenes_built"], 0);
  EXPECT_EQ(final_files(dir), files);

  // A lost file is rendered again, alone.
  fs::remove(dir / "out" / "c" / "f_0001.png");
  ASSERT_EQ(run_batch_env({"batch", jobs.string(), "--skip-existing", "--quiet"}).status, 0);
  s = summary_of(dir);
  EXPECT_EQ(s["frames"]["rendered"], 1);
  EXPECT_EQ(s["job_results"][2]["frames"]["rendered"], 1);
  EXPECT_EQ(final_files(dir), files);

  ASSERT_EQ(run_batch_env({"batch", jobs.string(), "--force", "--quiet"}).status, 0);
  EXPECT_EQ(summary_of(dir)["frames"]["rendered"], 10);
  EXPECT_EQ(final_files(dir), files);
}

TEST(BatchRun, AFailingJobDoesNotStopTheOthers) {
  const fs::path dir = batch_dir("failing");
  std::ofstream(dir / "blocker") << "a file where job b wants a directory";
  write_jobs(dir, kThreeJobs + job_entry("bad", "blocker/f_####.png"));
  const auto r = run_batch_env({"batch", (dir / "jobs.yaml").string(), "--quiet"});
  EXPECT_EQ(r.status, 73) << r.err;
  EXPECT_NE(r.err.find("pathcast: job 'bad' failed: cannot write frames into"), std::string::npos) << r.err;
  const auto s = summary_of(dir);
  EXPECT_EQ(s["exit_status"], 73);
  EXPECT_EQ(s["jobs"]["failed"], 1);
  EXPECT_EQ(s["frames"]["rendered"], 10);
  EXPECT_EQ(s["frames"]["failed"], 4);
  EXPECT_EQ(s["job_results"][3]["status"], "failed");
  EXPECT_EQ(s["job_results"][3]["exit_status"], 73);
  EXPECT_EQ(s["job_results"][0]["status"], "ok");
  EXPECT_EQ(final_files(dir).size(), 14u + 1u);  // + the blocker
}

TEST(BatchRun, AFailingVideoDoesNotStopTheOthers) {
  const fs::path dir = batch_dir("failing_video");
  write_jobs(dir, kThreeJobs + job_entry("v", "out/v/f_####.png", "video: v.mp4"));
  // No ffmpeg on this PATH: found before the job's first frame (nothing of
  // it is rendered for a video that cannot be made), the other jobs go on.
  const auto r =
      run_batch_env({"batch", (dir / "jobs.yaml").string(), "--quiet"}, {{"PATH", "/nonexistent"}});
  EXPECT_EQ(r.status, 73) << r.err;
  EXPECT_NE(r.err.find("pathcast: job 'v' failed: "), std::string::npos) << r.err;
  const auto s = summary_of(dir);
  EXPECT_EQ(s["frames"]["rendered"], 10);
  EXPECT_EQ(s["frames"]["failed"], 4);
  EXPECT_FALSE(fs::exists(dir / "out" / "v"));
  EXPECT_EQ(s["job_results"][3]["status"], "failed");
  EXPECT_EQ(s["job_results"][3]["video_encoded"], false);
  EXPECT_FALSE(fs::exists(dir / "v.mp4"));

  // With ffmpeg the video is made, and kept on the next run (complete).
  const auto ok = run_batch_env({"batch", (dir / "jobs.yaml").string(), "--quiet"});
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(summary_of(dir)["job_results"][3]["video_encoded"], true);
  ASSERT_TRUE(fs::exists(dir / "v.mp4"));
  EXPECT_GT(fs::file_size(dir / "v.mp4"), 0u);
  ASSERT_EQ(run_batch_env({"batch", (dir / "jobs.yaml").string(), "--quiet"}).status, 0);
  EXPECT_EQ(summary_of(dir)["job_results"][3]["video_encoded"], false);
}

TEST(BatchRun, SummaryGoesWhereAsked) {
  const fs::path dir = batch_dir("summary");
  const fs::path jobs = write_jobs(dir, kThreeJobs);
  const fs::path where = dir / "elsewhere" / "s.json";
  ASSERT_EQ(
      run_batch_env({"batch", jobs.string(), "--no-output", "--quiet", "--summary", where.string()}).status,
      0);
  EXPECT_FALSE(fs::exists(dir / "jobs.summary.json"));
  const auto s = read_json(where);
  EXPECT_EQ(s["mode"], "render");
  EXPECT_EQ(s["jobs_file"], jobs.string());
  EXPECT_EQ(s["shard"]["count"], 1);
}

TEST(BatchRun, DenoiseFollowsCommandLineThenJobThenScene) {
  // The scene says nothing (denoise: on); job a turns it off; the command
  // line's --denoise / --no-denoise wins over both (docs/quality.md).
  const std::string body =
      jobs_file("width: 48, height: 27, spp: 2, frames: 1",
                {job_entry("a", "out/a/f_####.png", "denoise: false"), job_entry("b", "out/b/f_####.png")});
  auto render = [](const std::string& name, const std::vector<std::string>& extra) {
    const fs::path dir = batch_dir(name);
    std::vector<std::string> args = {
        "render",  kScene,     kShort,     "-o",     (dir / "f_####.png").string(),
        "--width", "48",       "--height", "27",     "--spp",
        "2",       "--frames", "1",        "--quiet"};
    for (const auto& a : extra) args.push_back(a);
    const auto r = run_batch_env(args);
    EXPECT_EQ(r.status, 0) << r.err;
    return final_files(dir);
  };
  const auto on = render("denoise_on", {}), off = render("denoise_off", {"--no-denoise"});
  ASSERT_EQ(on.size(), 1u);
  EXPECT_NE(on, off) << "the filter changes the frame";
  EXPECT_EQ(on, render("denoise_flag", {"--denoise"}));

  const fs::path dir = batch_dir("denoise_batch");
  const fs::path jobs = write_jobs(dir, body);
  ASSERT_EQ(run_batch_env({"batch", jobs.string(), "--quiet"}).status, 0);
  EXPECT_EQ(final_files(dir / "out" / "a"), off);
  EXPECT_EQ(final_files(dir / "out" / "b"), on);
  const fs::path forced = batch_dir("denoise_batch_cli");
  ASSERT_EQ(run_batch_env({"batch", write_jobs(forced, body).string(), "--denoise", "--quiet"}).status, 0);
  EXPECT_EQ(final_files(forced / "out" / "a"), on);
  const fs::path none = batch_dir("denoise_batch_none");
  ASSERT_EQ(run_batch_env({"batch", write_jobs(none, body).string(), "--no-denoise", "--quiet"}).status, 0);
  EXPECT_EQ(final_files(none / "out" / "b"), off);
}
