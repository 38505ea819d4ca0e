// path/smoothing.h on synthetic tracks: a smooth curve (a full orbit with a
// bobbing height and a nodding camera) plus seeded noise, 300 to 3000 keys.
#include "path/smoothing.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "path/metrics.h"
#include "path/smoothing_fit.h"
#include "path_test_support.h"

namespace pathcast::path {
namespace {

using testing::axis_angle;
using testing::kPi;

constexpr double kDuration = 10.0;

glm::dvec3 true_position(double t) {
  return {4.0 * std::cos(0.5 * t), 1.5 + 0.3 * std::sin(1.3 * t), 4.0 * std::sin(0.5 * t)};
}
// Yaw makes a full turn over the track (no single log chart holds it), pitch nods.
glm::dquat true_orientation(double t) {
  return axis_angle({0, 1, 0}, -0.5 * t) * axis_angle({1, 0, 0}, -0.15 + 0.1 * std::sin(0.7 * t));
}

// Uniform noise from the raw 32-bit output of mt19937 (its sequence is fixed by the standard).
struct Noise {
  std::mt19937 gen;
  explicit Noise(unsigned seed) : gen(seed) {}
  double uniform() { return static_cast<double>(gen()) / 4294967296.0 - 0.5; }  // [−0.5, 0.5)
  glm::dvec3 vec(double amplitude) { return 2.0 * amplitude * glm::dvec3(uniform(), uniform(), uniform()); }
};

PathSpec noisy_track(int keys, unsigned seed, double position_noise, double angle_noise_rad) {
  Noise noise(seed);
  PathSpec spec;
  spec.fps = (keys - 1) / kDuration;
  for (int i = 0; i < keys; ++i) {
    Keyframe k;
    k.t = kDuration * i / (keys - 1);
    k.position = true_position(k.t) + noise.vec(position_noise);
    k.orientation = true_orientation(k.t) * quat_exp(0.5 * noise.vec(angle_noise_rad));
    spec.keys.push_back(k);
  }
  return spec;
}

// RMS distance and angle from the noise-free curve at the keys' times.
std::pair<double, double> error_to_truth(const CameraPath& curve, const PathSpec& keys) {
  double p = 0.0, a = 0.0;
  for (const Keyframe& k : keys.keys) {
    const Pose pose = curve.pose_at(k.t);
    p += std::pow(glm::length(pose.position - true_position(k.t)), 2);
    a += std::pow(rotation_angle_between(pose.orientation, true_orientation(k.t)), 2);
  }
  const double n = static_cast<double>(keys.keys.size());
  return {std::sqrt(p / n), std::sqrt(a / n)};
}

SmoothingOptions bounds(double max_deviation, double max_angle_deg) {
  SmoothingOptions options;
  options.max_deviation = max_deviation;
  options.max_angle = max_angle_deg * kPi / 180.0;
  return options;
}

// The result says it met the bounds, and its curve is within them at every
// input key's time, measured again.
::testing::AssertionResult keeps_bounds(const SmoothingResult& result, const PathSpec& input,
                                        const SmoothingOptions& options) {
  if (!result.met) return ::testing::AssertionFailure() << "the bounds were not met";
  const Deviation d = deviation_from_keys(CameraPath(result.spec), input);
  if (d.position > options.max_deviation || d.angle > options.max_angle)
    return ::testing::AssertionFailure()
           << "deviation " << d.position << " units, " << d.angle << " rad; bounds " << options.max_deviation
           << ", " << options.max_angle;
  return ::testing::AssertionSuccess();
}

class SmoothTrack : public ::testing::TestWithParam<int> {};

// Bounds a little above the noise (±2 cm and ±0.4° per axis): the fit must
// remove the noise without bending away from the curve. (The default D, 1 %
// of the extent, is 11 cm here: a curve that uses all of it is smoother but
// need not be nearer the truth; DefaultBounds below.)
TEST_P(SmoothTrack, StaysWithinBoundsCutsJerkAndApproachesTheTrueCurve) {
  const int keys = GetParam();
  const PathSpec input = noisy_track(keys, 7u + static_cast<unsigned>(keys), 0.02, 0.4 * kPi / 180.0);
  const SmoothingOptions options = bounds(0.05, 1.0);
  const SmoothingResult result = smooth_path(input, options);
  ASSERT_TRUE(keeps_bounds(result, input, options));
  EXPECT_LE(result.spec.keys.size(), input.keys.size());

  const CameraPath before(input), after(result.spec);
  const Deviation d = deviation_from_keys(after, input);

  const double jerk_before = position_metrics(before).rms_jerk, jerk_after = position_metrics(after).rms_jerk;
  const double ajerk_before = orientation_metrics(before).rms_angular_jerk;
  const double ajerk_after = orientation_metrics(after).rms_angular_jerk;
  EXPECT_GE(jerk_before / jerk_after, 10.0) << jerk_before << " -> " << jerk_after;
  EXPECT_GE(ajerk_before / ajerk_after, 10.0) << ajerk_before << " -> " << ajerk_after;
  RecordProperty("keys_after", static_cast<int>(result.spec.keys.size()));
  std::printf(
      "keys %d -> %zu; rms jerk %.4g -> %.4g (x%.1f); angular %.4g -> %.4g (x%.1f); dev %.4g/%.4g, "
      "%.4g/%.4g deg\n",
      keys, result.spec.keys.size(), jerk_before, jerk_after, jerk_before / jerk_after, ajerk_before,
      ajerk_after, ajerk_before / ajerk_after, d.position, options.max_deviation, d.angle * 180 / kPi,
      options.max_angle * 180 / kPi);

  const auto [p_in, a_in] = error_to_truth(before, input);
  const auto [p_out, a_out] = error_to_truth(after, input);
  EXPECT_LT(p_out, p_in);
  EXPECT_LT(a_out, a_in);
  std::printf("error to the true curve: %.4g -> %.4g units, %.4g -> %.4g deg\n", p_in, p_out,
              a_in * 180 / kPi, a_out * 180 / kPi);
}

INSTANTIATE_TEST_SUITE_P(Keys, SmoothTrack, ::testing::Values(300, 1000, 3000));

TEST(Smoothing, DefaultBoundsHoldAndCutJerk) {
  const PathSpec input = noisy_track(1000, 21u, 0.02, 0.4 * kPi / 180.0);
  const SmoothingOptions options = bounds(default_max_deviation(input), 1.0);
  const SmoothingResult result = smooth_path(input, options);
  ASSERT_TRUE(keeps_bounds(result, input, options));
  const CameraPath before(input), after(result.spec);
  EXPECT_GE(position_metrics(before).rms_jerk / position_metrics(after).rms_jerk, 10.0);
  EXPECT_GE(orientation_metrics(before).rms_angular_jerk / orientation_metrics(after).rms_angular_jerk, 10.0);
}

TEST(Smoothing, TightBoundsKeepTheInputKeysAndStillMeetThem) {
  const PathSpec input = noisy_track(300, 11u, 0.02, 0.4 * kPi / 180.0);
  // 5 mm, below the noise: only the input's own keys, moved, can meet it.
  const SmoothingOptions options = bounds(0.005, 0.1);
  const SmoothingResult result = smooth_path(input, options);
  ASSERT_TRUE(keeps_bounds(result, input, options));
  EXPECT_EQ(result.spec.keys.size(), input.keys.size());
}

TEST(Smoothing, ATripodPanKeepsItsPositionExactly) {
  // Default D is 0 for a camera that never moves: only rounding is allowed.
  PathSpec input = noisy_track(400, 13u, 0.0, 0.4 * kPi / 180.0);
  for (Keyframe& k : input.keys) k.position = {1.0, 2.0, 3.0};
  SmoothingOptions options;
  options.max_deviation = default_max_deviation(input);
  EXPECT_EQ(options.max_deviation, 0.0);
  options.max_angle = 1.0 * kPi / 180.0;
  const SmoothingResult result = smooth_path(input, options);
  ASSERT_TRUE(result.met);
  EXPECT_LT(result.spec.keys.size(), input.keys.size());
  EXPECT_LE(deviation_from_keys(CameraPath(result.spec), input).position, 1e-12);
  EXPECT_LE(deviation_from_keys(CameraPath(result.spec), input).angle, options.max_angle);
}

TEST(Smoothing, FixedKeyCountIsKept) {
  const PathSpec input = noisy_track(600, 3u, 0.02, 0.4 * kPi / 180.0);
  SmoothingOptions options;
  options.max_deviation = default_max_deviation(input);
  options.max_angle = 1.0 * kPi / 180.0;
  options.keys = 60;
  const SmoothingResult result = smooth_path(input, options);
  ASSERT_TRUE(result.met);
  EXPECT_EQ(result.spec.keys.size(), 60u);
}

TEST(Smoothing, BoundsThatCannotBeMetAreReported) {
  const PathSpec input = noisy_track(300, 5u, 0.02, 0.4 * kPi / 180.0);
  SmoothingOptions options;
  options.max_deviation = 0.001;
  options.max_angle = 1.0 * kPi / 180.0;
  options.keys = 5;  // five keys cannot follow the orbit within a millimetre
  const SmoothingResult result = smooth_path(input, options);
  EXPECT_FALSE(result.met);
  EXPECT_GT(result.deviation.position, options.max_deviation);
}

TEST(Smoothing, SameInputSameBytes) {
  const PathSpec input = noisy_track(500, 9u, 0.02, 0.4 * kPi / 180.0);
  SmoothingOptions options;
  options.max_deviation = default_max_deviation(input);
  options.max_angle = 1.0 * kPi / 180.0;
  const SmoothingResult a = smooth_path(input, options), b = smooth_path(input, options);
  ASSERT_EQ(a.spec.keys.size(), b.spec.keys.size());
  for (std::size_t i = 0; i < a.spec.keys.size(); ++i) {
    const Keyframe &x = a.spec.keys[i], &y = b.spec.keys[i];
    EXPECT_EQ(std::memcmp(&x.position, &y.position, sizeof x.position), 0);
    EXPECT_EQ(std::memcmp(&x.orientation, &y.orientation, sizeof x.orientation), 0);
    EXPECT_EQ(std::memcmp(&x.t, &y.t, sizeof x.t), 0);
  }
}

TEST(SmoothingFit, BasisIsTheBezierCurveOfDocsMotion) {
  // The basis rows reproduce CameraPath's bezier curve through the same keys.
  PathSpec spec = noisy_track(9, 1u, 0.5, 0.0);
  spec.keys[3].t += 0.3;  // uneven spacing
  std::vector<double> knots;
  for (const auto& k : spec.keys) knots.push_back(k.t);
  const BezierBasis basis(knots);
  const CameraPath curve(spec);
  for (double t = 0.0; t <= kDuration; t += 0.0731) {
    const BasisRow r = basis.value_row(t);
    glm::dvec3 p(0.0);
    for (int a = 0; a < 4; ++a) {
      const int j = r.segment - 1 + a;
      if (j >= 0 && j < basis.key_count())
        p += r.w[static_cast<std::size_t>(a)] * spec.keys[static_cast<std::size_t>(j)].position;
    }
    EXPECT_NEAR(glm::length(p - curve.pose_at(t).position), 0.0, 1e-12) << t;
  }
}

TEST(SmoothingFit, TinyWeightInterpolatesLargeWeightGivesAQuadratic) {
  std::vector<double> t;
  std::vector<glm::dvec3> y;
  Noise noise(2u);
  for (int i = 0; i < 40; ++i) t.push_back(0.1 * i), y.push_back(noise.vec(1.0));
  const BezierBasis basis(t);
  const auto exact = fit_penalised(basis, t, y, 0.0);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(glm::length(exact[i] - y[i]), 0.0, 1e-9);
  // Zero jerk everywhere: the keys of a least-squares quadratic, so the
  // third differences of the (evenly spaced) keys vanish.
  const auto flat = fit_penalised(basis, t, y, 1e12);
  for (std::size_t i = 3; i < t.size(); ++i) {
    const glm::dvec3 d3 = flat[i] - 3.0 * flat[i - 1] + 3.0 * flat[i - 2] - flat[i - 3];
    EXPECT_NEAR(glm::length(d3), 0.0, 1e-6);
  }
}

}  // namespace
}  // namespace pathcast::path
