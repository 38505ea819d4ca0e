// The video options of `pathcast batch` (docs/cli.md#batch, docs/formats.md#jobs):
// a job's video-codec and crf, the command line over them, and a codec
// whose container does not fit a job's video found before anything is written.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "batch_support.h"

namespace {

namespace fs = std::filesystem;
using namespace pathcast::testing;

const std::string kVideoJob = jobs_file("width: 32, height: 18, spp: 1, video-codec: vp9, crf: 40",
                                        {job_entry("a", "out/f_####.png", "video: out/a.webm")});

TEST(BatchVideo, TheJobsCodecIsUsed) {
  const fs::path dir = batch_dir("video_codec");
  const fs::path jobs = write_jobs(dir, kVideoJob);
  const auto r = run_batch_env({"batch", jobs.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(video_codec(dir / "out" / "a.webm"), "vp9");
  EXPECT_NE(r.err.find("video 4/4"), std::string::npos) << "the encoding's progress: " << r.err;
}

TEST(BatchVideo, ACommandLineCodecThatDoesNotFitAJobsVideoIs64AndWritesNothing) {
  const fs::path dir = batch_dir("video_codec_mismatch");
  const fs::path jobs = write_jobs(dir, kVideoJob);
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--video-codec", "prores"}, std::vector<std::string>{"--crf", "64"},
        std::vector<std::string>{"--video-codec", "h264", "--crf", "40"}}) {
    std::vector<std::string> args = {"batch", jobs.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = run_batch_env(args);
    SCOPED_TRACE(extra.front());
    EXPECT_EQ(r.status, 64) << r.err;
    EXPECT_EQ(lines_of(r.err).size(), 1u) << r.err;
    if (extra.front() == "--crf")
      EXPECT_NE(r.err.find("job 'a': --crf: expected a vp9 CRF from 0 to 63, found 64"), std::string::npos)
          << r.err;
    else
      EXPECT_NE(r.err.find("job 'a': --video-codec: a " + extra[1] + " video needs a"), std::string::npos)
          << r.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << "nothing written";
    EXPECT_FALSE(fs::exists(dir / "jobs.summary.json"));
  }
}

}  // namespace
