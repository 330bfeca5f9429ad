#pragma once
// The box a hunt searches (docs/design.md §4.10): the span of a grid's axes. n is an integer
// axis; kappa, t_f and c are continuous and searched in their logarithms (each is a positive
// scale), so a box of many decades is sampled evenly in decades.
#include <string>

#include "arcverify/solver/problem.hpp"
#include "arcverify/sweep/grid.hpp"

namespace arcverify {

struct HuntBox {
  int n_lo = 3, n_hi = 3;
  double kappa_lo = 1.0, kappa_hi = 1.0;  // kappa = Phi t_f^2 / c [-]
  double tf_lo = 1.0, tf_hi = 1.0;        // [s]
  double c_lo = 1.0, c_hi = 1.0;          // [m]
};

// One point of the box; Phi follows from kappa, t_f and c.
struct HuntCase {
  int n = 3;
  double kappa = 1.0;  // [-]
  double tf = 1.0;     // [s]
  double c = 1.0;      // [m]
  Problem problem() const { return {n, tf, kappa * c / (tf * tf), c}; }
  std::string id() const;  // the case id of problem(), as a sweep names the case
};

// The smallest box that holds every case of `grid`. Throws InvalidInput for a grid without cases.
HuntBox box_of(const Grid& grid);

// A point of the unit cube (kappa, t_f, c, each in [0, 1]) in the box, log-scaled, at n.
HuntCase case_at(const HuntBox& box, int n, double u_kappa, double u_tf, double u_c);
// The inverse of case_at for the continuous axes: each coordinate in [0, 1] (0 on a flat axis).
void unit_of(const HuntBox& box, const HuntCase& c, double& u_kappa, double& u_tf, double& u_c);
// n from u in [0, 1], log-weighted: each n gets the share ln((n + 1) / n) of the range's.
int n_at(const HuntBox& box, double u);

}  // namespace arcverify
