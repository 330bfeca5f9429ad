#pragma once
// Steps in a nightly series: where a change persists, not where one night was noisy.
//
// After asv's step detection (Friedrich et al. 2008): the series is taken as piecewise
// constant plus noise and fitted by the segmentation that minimises
//     sum over segments r of sum_{i in r} |y_i - median_r|  +  gamma * (segments - 1),
// solved exactly by dynamic programming (O(N^3), N at most a few hundred nights). The L1 cost
// and medians make one wild night cheap to absorb. Two rules of our own:
//   - every segment but the last has at least two points: a single night that comes back is
//     noise, never a step of its own;
//   - the last segment may be one point, so the latest night can start a step (it is reported
//     as such: tomorrow will confirm it or absorb it);
// and adjacent segments whose levels differ by less than min_step are merged.
// gamma = max(min_step, noise_multiple * sigma), sigma a robust noise estimate from the
// differences of neighbours (1.4826 * MAD / sqrt 2), used once there are enough points for it.
#include <cstddef>
#include <vector>

namespace arcverify::history {

struct StepRules {
  double min_step = 0;          // smallest change of level called a step, in the series' units
  double noise_multiple = 4.0;  // gamma in units of the noise estimate
  std::size_t min_points_for_noise = 6;  // fewer points: no noise estimate (gamma = min_step)
};

struct Segment {
  std::size_t first = 0, last = 0;  // inclusive indices into the series
  double level = 0;                 // the segment's median
};

// Oldest first; an empty series gives no segment.
std::vector<Segment> fit_segments(const std::vector<double>& y, const StepRules& rules);

// 1.4826 * median |y[i+1] - y[i]| / sqrt 2: the standard deviation of Gaussian noise, robust
// to the few differences that straddle a step. 0 for fewer than two points.
double noise_estimate(const std::vector<double>& y);

}  // namespace arcverify::history
