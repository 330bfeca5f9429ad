#include "arcverify/history/step_detection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace arcverify::history {
namespace {

double median_of(std::vector<double> v) {
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  const double upper = v[mid];
  if (v.size() % 2 == 1) return upper;
  const double lower = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid));
  return (lower + upper) / 2;
}

// cost[i][j]: the L1 cost of y[i..j] about its median.
std::vector<std::vector<double>> segment_costs(const std::vector<double>& y) {
  const std::size_t n = y.size();
  std::vector<std::vector<double>> cost(n, std::vector<double>(n, 0.0));
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> sorted;
    for (std::size_t j = i; j < n; ++j) {
      sorted.insert(std::upper_bound(sorted.begin(), sorted.end(), y[j]), y[j]);
      const double med = median_of(sorted);
      double c = 0;
      for (double v : sorted) c += std::fabs(v - med);
      cost[i][j] = c;
    }
  }
  return cost;
}

std::vector<Segment> best_segmentation(const std::vector<double>& y, double gamma) {
  const std::size_t n = y.size();
  const auto cost = segment_costs(y);
  constexpr double inf = std::numeric_limits<double>::infinity();
  // best[j]: the least penalised cost of y[0..j-1] ending a segment at j-1; from[j]: where
  // that last segment starts.
  std::vector<double> best(n + 1, inf);
  std::vector<std::size_t> from(n + 1, 0);
  best[0] = -gamma;  // the first segment pays no step
  for (std::size_t j = 1; j <= n; ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      const bool last = j == n;
      if (j - i < 2 && !last) continue;           // interior and first segments: two points
      if (j - i < 2 && last && i == 0) continue;  // a single point is no series
      if (best[i] == inf) continue;
      const double c = best[i] + gamma + cost[i][j - 1];
      if (c < best[j]) {
        best[j] = c;
        from[j] = i;
      }
    }
  }
  if (best[n] == inf) return {{0, n - 1, median_of(y)}};  // too short to split
  std::vector<Segment> segments;
  for (std::size_t j = n; j > 0; j = from[j]) {
    const std::size_t i = from[j];
    segments.push_back({i, j - 1,
                        median_of({y.begin() + static_cast<std::ptrdiff_t>(i),
                                   y.begin() + static_cast<std::ptrdiff_t>(j)})});
  }
  std::reverse(segments.begin(), segments.end());
  return segments;
}

std::vector<Segment> merge_small_steps(std::vector<Segment> s, const std::vector<double>& y,
                                       double min_step) {
  bool merged = true;
  while (merged && s.size() > 1) {
    merged = false;
    // Merge the pair with the smallest change first, so that a ramp is not folded greedily.
    std::size_t at = 0;
    double smallest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k + 1 < s.size(); ++k) {
      const double d = std::fabs(s[k + 1].level - s[k].level);
      if (d < smallest) {
        smallest = d;
        at = k;
      }
    }
    if (smallest < min_step) {
      s[at].last = s[at + 1].last;
      s[at].level = median_of({y.begin() + static_cast<std::ptrdiff_t>(s[at].first),
                               y.begin() + static_cast<std::ptrdiff_t>(s[at].last) + 1});
      s.erase(s.begin() + static_cast<std::ptrdiff_t>(at) + 1);
      merged = true;
    }
  }
  return s;
}

}  // namespace

double noise_estimate(const std::vector<double>& y) {
  if (y.size() < 2) return 0;
  std::vector<double> d;
  for (std::size_t i = 0; i + 1 < y.size(); ++i) d.push_back(std::fabs(y[i + 1] - y[i]));
  return 1.4826 * median_of(d) / std::sqrt(2.0);
}

std::vector<Segment> fit_segments(const std::vector<double>& y, const StepRules& rules) {
  if (y.empty()) return {};
  const double sigma = y.size() >= rules.min_points_for_noise ? noise_estimate(y) : 0.0;
  const double gamma = std::max(rules.min_step, rules.noise_multiple * sigma);
  return merge_small_steps(best_segmentation(y, gamma), y, rules.min_step);
}

}  // namespace arcverify::history
