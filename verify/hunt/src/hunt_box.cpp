#include "arcverify/hunt/hunt_box.hpp"

#include <algorithm>
#include <cmath>

#include "arcverify/results/case_id.hpp"

namespace arcverify {
namespace {

double log_scaled(double lo, double hi, double u) {
  if (!(hi > lo)) return lo;
  return std::clamp(std::exp(std::log(lo) + u * (std::log(hi) - std::log(lo))), lo, hi);
}

double unit(double lo, double hi, double v) {
  if (!(hi > lo)) return 0.0;
  return std::clamp((std::log(v) - std::log(lo)) / (std::log(hi) - std::log(lo)), 0.0, 1.0);
}

}  // namespace

std::string HuntCase::id() const {
  return case_id(problem());
}

HuntBox box_of(const Grid& grid) {
  if (grid.cases.empty()) throw InvalidInput("hunt: the grid " + grid.source + " has no cases");
  HuntBox b;
  const Problem& first = grid.cases.front().problem;
  b.n_lo = b.n_hi = first.n;
  b.tf_lo = b.tf_hi = first.tf;
  b.c_lo = b.c_hi = first.c;
  b.kappa_lo = b.kappa_hi = first.phi * first.tf * first.tf / first.c;
  for (const auto& gc : grid.cases) {
    const Problem& p = gc.problem;
    const double kappa = p.phi * p.tf * p.tf / p.c;
    b.n_lo = std::min(b.n_lo, p.n);
    b.n_hi = std::max(b.n_hi, p.n);
    b.kappa_lo = std::min(b.kappa_lo, kappa);
    b.kappa_hi = std::max(b.kappa_hi, kappa);
    b.tf_lo = std::min(b.tf_lo, p.tf);
    b.tf_hi = std::max(b.tf_hi, p.tf);
    b.c_lo = std::min(b.c_lo, p.c);
    b.c_hi = std::max(b.c_hi, p.c);
  }
  return b;
}

HuntCase case_at(const HuntBox& box, int n, double u_kappa, double u_tf, double u_c) {
  return {n, log_scaled(box.kappa_lo, box.kappa_hi, u_kappa),
          log_scaled(box.tf_lo, box.tf_hi, u_tf), log_scaled(box.c_lo, box.c_hi, u_c)};
}

void unit_of(const HuntBox& box, const HuntCase& c, double& u_kappa, double& u_tf, double& u_c) {
  u_kappa = unit(box.kappa_lo, box.kappa_hi, c.kappa);
  u_tf = unit(box.tf_lo, box.tf_hi, c.tf);
  u_c = unit(box.c_lo, box.c_hi, c.c);
}

int n_at(const HuntBox& box, double u) {
  const double lo = std::log(static_cast<double>(box.n_lo));
  const double hi = std::log(static_cast<double>(box.n_hi) + 1.0);
  const int n = static_cast<int>(std::floor(std::exp(lo + std::clamp(u, 0.0, 1.0) * (hi - lo))));
  return std::clamp(n, box.n_lo, box.n_hi);
}

}  // namespace arcverify
