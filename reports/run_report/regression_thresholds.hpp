#pragma once
// What the baseline diff calls a regression, each threshold named and explained in one line.
namespace arcverify::reports::regression {

// Median time per case up by more than this factor: slower.
inline constexpr double time_ratio = 2.0;
// Worst s_max error up by more than this factor...
inline constexpr double error_ratio = 10.0;
// ...and above the method's tolerance divided by this (a rise among 1e-16s is noise): less
// accurate.
inline constexpr double error_floor_tolerance_divisor = 100.0;

}  // namespace arcverify::reports::regression
