// Axis ticks at "nice" values: steps of 1, 2 or 5 times a power of ten
// (Heckbert, "Nice numbers for graph labels", Graphics Gems 1990).
#pragma once

#include <string>
#include <vector>

namespace pathcast::plot {

// The smallest step of the form {1, 2, 5}·10^k that divides [lo, hi] into at
// most `max_intervals` intervals (max_intervals >= 1; hi > lo).
double nice_step(double lo, double hi, int max_intervals);

// Multiples of `step` inside [lo, hi] (both ends included up to rounding).
std::vector<double> ticks_in(double lo, double hi, double step);

// A tick value with as many decimals as the step needs ("0.25" for step
// 0.05 shows "0.25"; never "-0").
std::string format_tick(double value, double step);

}  // namespace pathcast::plot
