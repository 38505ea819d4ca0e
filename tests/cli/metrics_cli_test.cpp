// `pathcast metrics` end to end (docs/motion.md#smoothness-metrics, docs/cli.md#metrics): the JSON shape, the
// table, method lists and exit codes, on a path file written by the test.
#include <gtest/gtest.h>

#include <cmath>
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

class MetricsCli : public ScratchTest {
 protected:
  void SetUp() override { make_dir("metrics"); }

  RunResult metrics(std::vector<std::string> args) {
    args.insert(args.begin(), "metrics");
    return run_pathcast(args);
  }
};

// Five keys, unevenly spaced, every orientation form of docs/formats.md#orientation-forms.
const char* kUnevenPath = R"(camera-path: 1
fps: 30
interpolation: {orientation: squad, position: bezier}
keys:
  - {t: 0.0, position: [0, 1, 6], look_at: [0, 1, 0]}
  - {t: 1.0, position: [3, 2, 4], look_at: [0, 1, 0]}
  - {t: 3.5, position: [5, 1, -1], euler_deg: {yaw: 140, pitch: 10, roll: 0}}
  - {t: 4.0, position: [2, 3, -3], look_at: [0, 0, 0]}
  - {t: 6.0, position: [-2, 1, 0], quat_wxyz: [0.9, 0.1, 0.4, 0]}
)";

std::set<std::string> keys_of(const nlohmann::json& object) {
  std::set<std::string> keys;
  for (const auto& [k, v] : object.items()) keys.insert(k);
  return keys;
}

}  // namespace

TEST_F(MetricsCli, JsonHasExactlyTheShapeOfTheSpec) {
  const std::string file = write("uneven.yaml", kUnevenPath);
  const RunResult r =
      metrics({file, "--orientation", "slerp,squad", "--position", "linear,bezier", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(keys_of(j), (std::set<std::string>{"path", "duration", "keys", "orientation", "position"}));
  EXPECT_EQ(j["path"], file);
  EXPECT_DOUBLE_EQ(j["duration"].get<double>(), 6.0);
  EXPECT_EQ(j["keys"], 5);
  EXPECT_EQ(keys_of(j["orientation"]), (std::set<std::string>{"slerp", "squad"}));
  EXPECT_EQ(keys_of(j["position"]), (std::set<std::string>{"linear", "bezier"}));
  for (const auto& [name, m] : j["orientation"].items()) {
    EXPECT_EQ(keys_of(m),
              (std::set<std::string>{"max_omega_jump", "max_alpha_jump", "rms_angular_accel",
                                     "rms_angular_jerk", "ldlj_angular", "sparc_angular",
                                     "total_rotation_deg", "peak_angular_speed", "omega_jumps",
                                     "peak_angular_accel", "ldlj_angular_sampled", "sparc_angular_sampled"}))
        << name;
    ASSERT_EQ(m["omega_jumps"].size(), 3u);  // keys 1, 2, 3
    for (const auto& [k, v] : m.items())
      if (k != "omega_jumps" && k != "ldlj_angular") {
        EXPECT_TRUE(v.is_number()) << name << " " << k;
      }
  }
  for (const auto& [name, m] : j["position"].items()) {
    EXPECT_EQ(keys_of(m),
              (std::set<std::string>{"max_velocity_jump", "max_accel_jump", "rms_jerk", "ldlj_linear",
                                     "sparc_linear", "length", "peak_speed", "velocity_jumps", "peak_accel",
                                     "ldlj_linear_sampled", "sparc_linear_sampled"}))
        << name;
    ASSERT_EQ(m["velocity_jumps"].size(), 3u);
  }
  // The properties the methods promise (docs/motion.md#interpolation), through the whole pipeline.
  const auto& squad = j["orientation"]["squad"];
  const auto& slerp = j["orientation"]["slerp"];
  EXPECT_LE(squad["max_omega_jump"].get<double>(), 1e-6 * squad["peak_angular_speed"].get<double>());
  EXPECT_GT(slerp["max_omega_jump"].get<double>(), 0.1);
  EXPECT_TRUE(squad["ldlj_angular"].is_number());
  EXPECT_TRUE(slerp["ldlj_angular"].is_null());  // +inf: constant ω inside every segment
  const auto& bezier = j["position"]["bezier"];
  EXPECT_LE(bezier["max_velocity_jump"].get<double>(), 1e-9 * bezier["peak_speed"].get<double>());
  EXPECT_GT(j["position"]["linear"]["max_velocity_jump"].get<double>(), 1.0);
  // Linear length: the polyline through the keys.
  const double polyline =
      std::sqrt(9 + 1 + 4) + std::sqrt(4 + 1 + 25) + std::sqrt(9 + 4 + 4) + std::sqrt(16 + 4 + 9);
  EXPECT_NEAR(j["position"]["linear"]["length"].get<double>(), polyline, 1e-9);
}

TEST_F(MetricsCli, DefaultsToTheFilesMethods) {
  const RunResult r = metrics({write("uneven.yaml", kUnevenPath), "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(keys_of(j["orientation"]), (std::set<std::string>{"squad"}));
  EXPECT_EQ(keys_of(j["position"]), (std::set<std::string>{"bezier"}));
}

TEST_F(MetricsCli, LoopCountsEveryKey) {
  const std::string file = write("loop.yaml", R"(camera-path: 1
loop: true
duration: 8
interpolation: {orientation: slerp, position: linear}
keys:
  - {t: 0, position: [4, 1, 0], look_at: [0, 1, 0]}
  - {t: 2, position: [0, 1, 4], look_at: [0, 1, 0]}
  - {t: 5, position: [-4, 1, 0], look_at: [0, 1, 0]}
)");
  const RunResult r = metrics({file, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["duration"].get<double>(), 8.0);
  EXPECT_EQ(j["orientation"]["slerp"]["omega_jumps"].size(), 3u);
  EXPECT_EQ(j["position"]["linear"]["velocity_jumps"].size(), 3u);
  // Linear loop: the closed polygon.
  const double perimeter = 2 * std::sqrt(32.0) + 8.0;
  EXPECT_NEAR(j["position"]["linear"]["length"].get<double>(), perimeter, 1e-9);
}

TEST_F(MetricsCli, TableHasMethodsAsColumnsAndUnitsInLabels) {
  const RunResult r =
      metrics({write("uneven.yaml", kUnevenPath), "--orientation", "slerp,squad,squad-uniform"});
  ASSERT_EQ(r.status, 0) << r.err;
  // Header line of the orientation block lists the methods in order.
  const auto header = r.out.find("orientation ");
  ASSERT_NE(header, std::string::npos) << r.out;
  const std::string line = r.out.substr(header, r.out.find('\n', header) - header);
  const auto a = line.find("slerp"), b = line.find("squad "), c = line.find("squad-uniform");
  EXPECT_TRUE(a != std::string::npos && b != std::string::npos && c != std::string::npos && a < b && b < c)
      << line;
  for (const char* label : {"max omega jump [rad/s]", "total rotation [deg]", "SPARC angular",
                            "length [units]", "peak speed [units/s]", "omega jump, key 2 (t=3.5 s) [rad/s]"})
    EXPECT_NE(r.out.find(label), std::string::npos) << label;
}

TEST_F(MetricsCli, UnknownMethodIsAUsageErrorListingTheValidOnes) {
  const std::string file = write("uneven.yaml", kUnevenPath);
  RunResult r = metrics({file, "--orientation", "squad,sqaud"});
  EXPECT_EQ(r.status, 64);
  EXPECT_NE(r.err.find("sqaud"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("slerp, squad, squad-uniform"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  r = metrics({file, "--position", "cubic"});
  EXPECT_EQ(r.status, 64);
  EXPECT_NE(r.err.find("linear, bezier, lagrange"), std::string::npos) << r.err;
}

TEST_F(MetricsCli, MissingFileIsNoInput) {
  const RunResult r = metrics({(dir_ / "absent.yaml").string()});
  EXPECT_EQ(r.status, 66) << r.err;
  EXPECT_NE(r.err.find("absent.yaml"), std::string::npos);
}
