// `pathcast check`, `retime` and `--check` end to end (docs/check.md): exit
// statuses, the JSON shape, and that a failing --check writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "run_pathcast.h"
#include "scratch_test.h"

namespace fs = std::filesystem;
using namespace pathcast::testing;

namespace {

class CheckCli : public ScratchTest {
 protected:
  void SetUp() override {
    make_dir("check");
    scene_ = write("room.yaml", kRoom);
    inside_ = write("inside.yaml", kInside);
    leaving_ = write("leaving.yaml", kLeaving);
  }

  // A room [-2, 2] × [0, 3] × [-3, 3], one object per face.
  static constexpr const char* kRoom = R"(scene: 1
render: {width: 16, height: 12, spp: 1, integrator: albedo}
objects:
  - {plane: {point: [0, 0, 0], normal: [0, 1, 0], size: 6}, name: floor}
  - {plane: {point: [0, 3, 0], normal: [0, -1, 0], size: 6}, name: ceiling}
  - {plane: {point: [2, 1.5, 0], normal: [-1, 0, 0], size: 6}, name: east wall}
  - {plane: {point: [-2, 1.5, 0], normal: [1, 0, 0], size: 6}, name: west wall}
  - {plane: {point: [0, 1.5, -3], normal: [0, 0, 1], size: 6}, name: north wall}
  - {plane: {point: [0, 1.5, 3], normal: [0, 0, -1], size: 6}, name: south wall}
)";
  static constexpr const char* kInside = R"(camera-path: 1
fps: 10
keys:
  - {t: 0, position: [0, 1.5, -1], look_at: [0, 1.5, -3]}
  - {t: 1, position: [0, 1.5, 1], look_at: [0, 1.5, 3]}
)";
  static constexpr const char* kLeaving = R"(camera-path: 1
fps: 10
keys:
  - {t: 0, position: [0, 1.5, 0], look_at: [1, 1.5, 0]}
  - {t: 2, position: [4, 1.5, 0], look_at: [5, 1.5, 0]}
)";

  std::string scene_, inside_, leaving_;
};

std::set<std::string> keys_of(const nlohmann::json& object) {
  std::set<std::string> keys;
  for (const auto& [k, v] : object.items()) keys.insert(k);
  return keys;
}

TEST_F(CheckCli, ExitZeroWhenClearOneWhenTheCameraLeavesThroughAWall) {
  const RunResult clear = run_pathcast({"check", scene_, inside_, "--clearance", "1"});
  EXPECT_EQ(clear.status, 0) << clear.err;
  EXPECT_NE(clear.out.find("collisions: none"), std::string::npos) << clear.out;
  EXPECT_NE(clear.out.find("min clearance: 1.5"), std::string::npos) << clear.out;

  const RunResult too_close = run_pathcast({"check", scene_, inside_, "--clearance", "1.6"});
  EXPECT_EQ(too_close.status, 1) << too_close.out;

  const RunResult leaving = run_pathcast({"check", scene_, leaving_, "--json"});
  ASSERT_EQ(leaving.status, 1) << leaving.err;
  const nlohmann::json j = nlohmann::json::parse(leaving.out);
  EXPECT_EQ(keys_of(j), (std::set<std::string>{"collisions", "min_clearance", "below_clearance"}));
  ASSERT_EQ(j["collisions"].size(), 1u);
  const auto& c = j["collisions"][0];
  EXPECT_EQ(keys_of(c), (std::set<std::string>{"t", "frame", "position", "object"}));
  EXPECT_NEAR(c["t"].get<double>(), 1.0, 1e-6);  // x = 2 at t = 1 on the straight line
  EXPECT_EQ(c["frame"], 10);
  EXPECT_EQ(c["object"]["name"], "east wall");
  EXPECT_EQ(c["object"]["index"], 2);
  EXPECT_EQ(keys_of(j["min_clearance"]),
            (std::set<std::string>{"distance", "t", "frame", "position", "object"}));
  EXPECT_NEAR(j["min_clearance"]["distance"].get<double>(), 0.0, 1e-6);
  ASSERT_GE(j["below_clearance"].size(), 1u);
  EXPECT_EQ(keys_of(j["below_clearance"][0]), (std::set<std::string>{"t0", "t1", "min_distance"}));
}

TEST_F(CheckCli, BadUsageAndBadInputHaveTheirStatuses) {
  EXPECT_EQ(run_pathcast({"check", scene_, inside_, "--clearance", "0"}).status, 64);
  EXPECT_EQ(run_pathcast({"check", scene_, inside_, "--clearance", "-1"}).status, 64);
  EXPECT_EQ(run_pathcast({"check", scene_, inside_, "--fps", "0"}).status, 64);
  EXPECT_EQ(run_pathcast({"check", scene_}).status, 64);
  EXPECT_EQ(run_pathcast({"check", scene_, (dir_ / "none.yaml").string()}).status, 66);
  const std::string bad = write("bad.yaml", "camera-path: 1\nkeys:\n  - {t: 0, postion: [0, 0, 0]}\n");
  const RunResult r = run_pathcast({"check", scene_, bad});
  EXPECT_EQ(r.status, 65);
  EXPECT_NE(r.err.find("bad.yaml:3:"), std::string::npos) << r.err;
}

TEST_F(CheckCli, RenderWithCheckWritesNothingOnAFailingPath) {
  const fs::path out = dir_ / "frames";
  const RunResult r =
      run_pathcast({"render", scene_, leaving_, "-o", (out / "f_####.png").string(), "--check"});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("east wall"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(
      run_pathcast({"render", scene_, leaving_, "-o", (out / "f_####.png").string(), "--clearance", "1"})
          .status,
      64);  // --clearance without --check

  const RunResult ok = run_pathcast({"render", scene_, inside_, "-o", (out / "f_####.png").string(),
                                     "--check", "--clearance", "1", "--frames", "0-1", "--quiet"});
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(fs::exists(out / "f_0001.png"));

  const fs::path cmp = dir_ / "compare";
  const RunResult c = run_pathcast({"compare", scene_, leaving_, "-o", cmp.string(), "--check"});
  EXPECT_EQ(c.status, 1) << c.err;
  EXPECT_FALSE(fs::exists(cmp));
}

TEST_F(CheckCli, BatchWithCheckRefusesBeforeRenderingAnyJob) {
  const fs::path out = dir_ / "batch";
  const std::string jobs =
      write("jobs.yaml",
            "batch: 1\njobs:\n"
            "  - {name: inside, scene: room.yaml, path: inside.yaml, output: batch/a/f_####.png}\n"
            "  - {name: leaving, scene: room.yaml, path: leaving.yaml, output: batch/b/f_####.png}\n");
  const RunResult r = run_pathcast({"batch", jobs, "--check", "--quiet"});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("job 'leaving'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(dir_ / "jobs.summary.json"));
}

}  // namespace
