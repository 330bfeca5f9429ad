#include "plot_cells.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace arcverify::reports {
namespace {

// The bin of x in [lo, hi] of `count` equal bins, and its centre.
double bin_centre(double x, double lo, double hi, int count) {
  if (!(hi > lo)) return lo;
  const int i = std::clamp(static_cast<int>((x - lo) / (hi - lo) * count), 0, count - 1);
  return lo + (i + 0.5) * (hi - lo) / count;
}

}  // namespace

PlotCells::PlotCells(const std::vector<Problem>& cases) {
  std::set<std::pair<int, double>> pairs;
  log_lo_ = INFINITY, log_hi_ = -INFINITY;
  n_lo_ = 1 << 30, n_hi_ = 0;
  for (const auto& p : cases) {
    const double k = kappa(p);
    if (pairs.size() <= max_exact_cells) pairs.emplace(p.n, k);
    if (k > 0 && std::isfinite(k)) {
      log_lo_ = std::min(log_lo_, std::log10(k));
      log_hi_ = std::max(log_hi_, std::log10(k));
    }
    n_lo_ = std::min(n_lo_, p.n);
    n_hi_ = std::max(n_hi_, p.n);
  }
  exact_ = pairs.size() <= max_exact_cells;
}

std::pair<double, double> PlotCells::cell(int n, double kappa) const {
  if (exact_) return {n, kappa};
  const int width = (n_hi_ - n_lo_ + bins) / bins;        // ceil(values / bins)
  const int first = n_lo_ + (n - n_lo_) / width * width;  // the first n of its bin
  const double n_cell = first + (width - 1) / 2.0;
  const double log_k = std::log10(kappa);
  const double k_cell =
      std::isfinite(log_k) ? std::pow(10.0, bin_centre(log_k, log_lo_, log_hi_, bins)) : kappa;
  return {n_cell, k_cell};
}

}  // namespace arcverify::reports
