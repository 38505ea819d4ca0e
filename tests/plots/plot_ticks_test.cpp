// Nice tick steps (1-2-5 series) and their labels.
#include "plot/plot_ticks.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pathcast::plot {
namespace {

TEST(PlotTicks, StepIsTheSmallest125ValueThatFits) {
  EXPECT_DOUBLE_EQ(nice_step(0, 1, 5), 0.2);
  EXPECT_DOUBLE_EQ(nice_step(0, 1, 10), 0.1);
  EXPECT_DOUBLE_EQ(nice_step(0, 1, 4), 0.5);  // 0.2 would need five intervals
  EXPECT_DOUBLE_EQ(nice_step(0, 10, 5), 2);
  EXPECT_DOUBLE_EQ(nice_step(0, 7.3, 5), 2);
  EXPECT_DOUBLE_EQ(nice_step(0, 7.3, 3), 5);
  EXPECT_DOUBLE_EQ(nice_step(-3, 3, 6), 1);
  EXPECT_DOUBLE_EQ(nice_step(100, 1100, 2), 500);
  EXPECT_DOUBLE_EQ(nice_step(0, 0.037, 4), 0.01);
  EXPECT_DOUBLE_EQ(nice_step(0, 6, 2), 5);
}

TEST(PlotTicks, EveryStepIsOneTwoOrFiveTimesAPowerOfTen) {
  for (double span : {0.0013, 0.07, 0.9, 1.0, 3.7, 12.0, 99.0, 1234.5})
    for (int n = 1; n <= 12; ++n) {
      const double s = nice_step(-0.3 * span, 0.7 * span, n);
      EXPECT_LE(span / s, n * (1 + 1e-9)) << span << " " << n;
      const double mantissa = s / std::pow(10.0, std::floor(std::log10(s) + 1e-12));
      EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
                  std::abs(mantissa - 5) < 1e-9)
          << s;
      // The next smaller 1-2-5 value would not fit: the step is the smallest.
      const double smaller = std::abs(mantissa - 1) < 1e-9   ? s / 2
                             : std::abs(mantissa - 2) < 1e-9 ? s / 2
                                                             : s * 0.4;
      EXPECT_GT(span / smaller, n * (1 + 1e-9)) << span << " " << n;
    }
}

TEST(PlotTicks, TicksAreTheMultiplesInsideTheRange) {
  const std::vector<double> t = ticks_in(-1.3, 2.1, 0.5);
  const std::vector<double> want{-1.0, -0.5, 0.0, 0.5, 1.0, 1.5, 2.0};
  ASSERT_EQ(t.size(), want.size());
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(t[i], want[i], 1e-12);
  EXPECT_FALSE(std::signbit(t[2])) << "zero is +0";
  // Ends that are multiples are included despite rounding (0.1·3 != 0.3).
  EXPECT_EQ(ticks_in(0.0, 0.3, 0.1).size(), 4u);
  EXPECT_EQ(ticks_in(0.1, 0.3, 0.1).size(), 3u);
}

TEST(PlotTicks, LabelsHaveTheDecimalsTheStepNeeds) {
  EXPECT_EQ(format_tick(3, 1), "3");
  EXPECT_EQ(format_tick(20, 10), "20");
  EXPECT_EQ(format_tick(1.5, 0.5), "1.5");
  EXPECT_EQ(format_tick(0.25, 0.05), "0.25");
  EXPECT_EQ(format_tick(0.2, 0.2), "0.2");
  EXPECT_EQ(format_tick(0.002, 0.002), "0.002");
  EXPECT_EQ(format_tick(-1e-17, 0.5), "0.0");
  EXPECT_EQ(format_tick(-0.5, 0.5), "-0.5");
}

}  // namespace
}  // namespace pathcast::plot
