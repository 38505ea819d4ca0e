// Shards of a batch (docs/cli.md#shards): --shard I/N and the scheduler variables take
// every N-th (job, frame) pair of the whole batch; the shards are disjoint,
// balanced, and their union is the unsharded run byte for byte. A shard
// encodes no video; --encode-only does, once every frame exists.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>

#include "batch_support.h"

namespace {

namespace fs = std::filesystem;
using namespace pathcast::testing;

// 10 pairs in the batch's order: a0 a1 a2 a3 b1 b2 c0 c1 c2 c3.
const std::string kJobs =
    jobs_file("width: 48, height: 27, spp: 1",
              {job_entry("a", "out/a/f_####.png", "video: out/a.mp4"),
               job_entry("b", "out/b/f_####.png", "frames: 1-2, integrator: normals"),
               job_entry("c", "out/c/f_####.exr", "", "@SRC@/tests/data/jobs/inputs/sphere.yaml")});

const std::vector<std::string> kPairs = {
    "out/a/f_0000.png", "out/a/f_0001.png", "out/a/f_0002.png", "out/a/f_0003.png", "out/b/f_0001.png",
    "out/b/f_0002.png", "out/c/f_0000.exr", "out/c/f_0001.exr", "out/c/f_0002.exr", "out/c/f_0003.exr"};

// The frames of the whole batch, rendered once without shards (no video:
// frames only, to compare with the shards' union).
const std::map<std::string, std::string>& unsharded() {
  static const std::map<std::string, std::string> files = [] {
    const fs::path dir = run_jobs("unsharded", kJobs);
    EXPECT_TRUE(fs::exists(dir / "out" / "a.mp4")) << "an unsharded run encodes the video";
    fs::remove(dir / "out" / "a.mp4");
    return final_files(dir);
  }();
  return files;
}

std::set<std::string> names(const std::map<std::string, std::string>& files) {
  std::set<std::string> out;
  for (const auto& [name, bytes] : files) out.insert(name);
  return out;
}

// The pairs shard I/N owns: indices I, I+N, …
std::set<std::string> expected_shard(int index, int count) {
  std::set<std::string> out;
  for (std::size_t i = static_cast<std::size_t>(index); i < kPairs.size();
       i += static_cast<std::size_t>(count))
    out.insert(kPairs[i]);
  return out;
}

// Runs `count` shards into one fresh directory, each from the environment
// `env(i)` and the extra arguments `args(i)` (none when not given), checking
// that each adds exactly its pairs and says it was sharded by `source`.
void run_shards(const std::string& name, int count, const std::string& source,
                const std::function<EnvOverrides(int)>& env,
                const std::function<std::vector<std::string>(int)>& args = nullptr) {
  const fs::path dir = batch_dir(name);
  write_jobs(dir, kJobs);
  std::set<std::string> before;
  for (int i = 0; i < count; ++i) {
    SCOPED_TRACE(name + " shard " + std::to_string(i));
    std::vector<std::string> a = {"batch", (dir / "jobs.yaml").string(), "--quiet"};
    if (args) {
      const auto extra = args(i);
      a.insert(a.end(), extra.begin(), extra.end());
    }
    const auto r = run_batch_env(a, env(i));
    ASSERT_EQ(r.status, 0) << r.err;
    const std::set<std::string> after = names(final_files(dir));
    std::set<std::string> added;
    for (const auto& f : after)
      if (!before.count(f)) added.insert(f);
    EXPECT_EQ(added, expected_shard(i, count));
    before = after;
    const auto s = read_json(
        dir / ("jobs.summary.shard-" + std::to_string(i) + "-of-" + std::to_string(count) + ".json"));
    EXPECT_EQ(s["shard"]["index"], i);
    EXPECT_EQ(s["shard"]["count"], count);
    EXPECT_EQ(s["shard"]["source"], source);
    EXPECT_EQ(s["frames"]["batch"], 10);
    EXPECT_EQ(s["frames"]["owned"], static_cast<int>(expected_shard(i, count).size()));
    EXPECT_FALSE(fs::exists(dir / "out" / "a.mp4")) << "a shard encodes no video";
  }
  EXPECT_FALSE(fs::exists(dir / "jobs.summary.json"));
  EXPECT_EQ(final_files(dir), unsharded()) << "the union of the shards is the unsharded run";
}

}  // namespace

TEST(BatchShards, ShardFlagPartitionsAllPairsOfTheBatch) {
  run_shards(
      "flag", 3, "--shard", [](int) { return EnvOverrides{}; },
      [](int i) {
        return std::vector<std::string>{"--shard", std::to_string(i) + "/3"};
      });
}

TEST(BatchShards, SlurmArrayVariables) {
  run_shards("slurm_count", 3, "slurm", [](int i) {
    return EnvOverrides{{"SLURM_ARRAY_TASK_ID", std::to_string(i)}, {"SLURM_ARRAY_TASK_COUNT", "3"}};
  });
  // An array 5-8: I = ID - MIN, N = MAX - MIN + 1.
  run_shards("slurm_min_max", 4, "slurm", [](int i) {
    return EnvOverrides{{"SLURM_ARRAY_TASK_ID", std::to_string(5 + i)},
                        {"SLURM_ARRAY_TASK_MIN", "5"},
                        {"SLURM_ARRAY_TASK_MAX", "8"}};
  });
}

TEST(BatchShards, KubernetesIndexedJobVariables) {
  run_shards("kubernetes", 2, "kubernetes", [](int i) {
    return EnvOverrides{{"JOB_COMPLETION_INDEX", std::to_string(i)}, {"PATHCAST_SHARDS", "2"}};
  });
}

TEST(BatchShards, TheFlagWinsOverTheEnvironmentAndBadVariablesAreUsageErrors) {
  const fs::path dir = batch_dir("flag_wins");
  write_jobs(dir, kJobs);
  const auto r = run_batch_env({"batch", (dir / "jobs.yaml").string(), "--quiet", "--shard", "1/5"},
                               {{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_COUNT", "2"}});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(names(final_files(dir)), expected_shard(1, 5));
  const auto bad =
      run_batch_env({"batch", (dir / "jobs.yaml").string(), "--quiet"}, {{"JOB_COMPLETION_INDEX", "0"}});
  EXPECT_EQ(bad.status, 64);
  EXPECT_NE(bad.err.find("PATHCAST_SHARDS"), std::string::npos) << bad.err;
}

TEST(BatchShards, EncodeOnlyAfterEveryShard) {
  const fs::path dir = batch_dir("encode_only");
  const std::string jobs = write_jobs(dir, kJobs).string();
  ASSERT_EQ(run_batch_env({"batch", jobs, "--quiet", "--shard", "0/2"}).status, 0);
  // Frame 1 of job a belongs to shard 1, not rendered yet.
  const auto early = run_batch_env({"batch", jobs, "--encode-only"});
  EXPECT_EQ(early.status, 66) << early.err;
  EXPECT_NE(early.err.find("pathcast: job 'a' failed: cannot encode " + (dir / "out" / "a.mp4").string() +
                           ": frame 1 of 4 is missing (" + (dir / "out" / "a" / "f_0001.png").string() + ")"),
            std::string::npos)
      << early.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "a.mp4"));
  ASSERT_EQ(run_batch_env({"batch", jobs, "--quiet", "--shard", "1/2"}).status, 0);
  EXPECT_FALSE(fs::exists(dir / "out" / "a.mp4"));
  const auto encode = run_batch_env({"batch", jobs, "--encode-only"});
  ASSERT_EQ(encode.status, 0) << encode.err;
  ASSERT_TRUE(fs::exists(dir / "out" / "a.mp4"));
  EXPECT_GT(fs::file_size(dir / "out" / "a.mp4"), 0u);
  const auto s = read_json(dir / "jobs.summary.encode.json");
  EXPECT_EQ(s["mode"], "encode-only");
  EXPECT_EQ(s["job_results"][0]["video_encoded"], true);
  EXPECT_EQ(s["frames"]["rendered"], 0);
}
