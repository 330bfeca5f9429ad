#pragma once
// The (n, kappa) cells that plots of many results aggregate over, so that report.html stays a
// few MB at any grid size: the exact (n, kappa) pairs while there are at most max_exact_cells of
// them, else bins (kappa logarithmic; n too where it spans more values than bins).
#include <utility>
#include <vector>

#include "arcverify/solver/problem.hpp"

namespace arcverify::reports {

class PlotCells {
 public:
  static constexpr std::size_t max_exact_cells = 2500;
  static constexpr int bins = 50;

  // The cases of a comparison (Comparison::cases).
  explicit PlotCells(const std::vector<Problem>& cases);

  bool exact() const { return exact_; }
  // The cell's point: (n, kappa) itself, or the centre of its bins (geometric in kappa).
  std::pair<double, double> cell(int n, double kappa) const;

 private:
  bool exact_ = true;
  double log_lo_ = 0.0, log_hi_ = 0.0;
  int n_lo_ = 0, n_hi_ = 0;
};

}  // namespace arcverify::reports
